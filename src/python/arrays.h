// arrays.h — numpy arrays to and from the library's buffers, for the module's parts.
//
// Every array handed to Python is a fresh C-contiguous copy that Python owns: the library's
// buffers never outlive the call that made them. Every array taken from Python is checked for
// its shape and finite values first, with one line naming the argument and what was expected.
// Needs the GIL.
#pragma once

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

namespace synopsis::python {

namespace py = pybind11;

// A C-ordered double array, converted from any number type or nested list.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

template <typename T>
py::array_t<T> vector_array(const std::vector<T>& values) {
  return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

// Points, one Vector3 each, as an array of `shape` with a last axis of 3.
py::array_t<double> points_array(const std::vector<Eigen::Vector3d>& points, std::vector<py::ssize_t> shape);
// An Eigen matrix as a rows x columns array of the same number type.
py::array_t<double> matrix_array(const Eigen::MatrixXd& matrix);
py::array_t<float> matrix_array(const Eigen::MatrixXf& matrix);

// "(20, 3)".
std::string shape_text(const py::array& array);

// InputError "<what>: expected <expected>, found shape (...)" unless `array` has as many
// dimensions as `sizes` and those sizes (-1 = any), and "<what>[i, j]: expected a finite number,
// found nan" unless every value is finite.
void check_array(const DoubleArray& array, const std::string& what, const std::vector<py::ssize_t>& sizes,
                 const std::string& expected);

}  // namespace synopsis::python
