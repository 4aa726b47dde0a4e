#include "python/arrays.h"

#include <cmath>
#include <sstream>

#include "util/error.h"

namespace synopsis::python {

py::array_t<double> points_array(const std::vector<Eigen::Vector3d>& points, std::vector<py::ssize_t> shape) {
  py::array_t<double> out(shape);
  SYNOPSIS_CHECK_EQ(static_cast<size_t>(out.size()), 3 * points.size());
  double* to = out.mutable_data();
  for (const Eigen::Vector3d& p : points) {
    *to++ = p.x();
    *to++ = p.y();
    *to++ = p.z();
  }
  return out;
}

namespace {

template <typename T>
py::array_t<T> matrix_copy(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& matrix) {
  py::array_t<T> out({static_cast<py::ssize_t>(matrix.rows()), static_cast<py::ssize_t>(matrix.cols())});
  auto to = out.template mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < matrix.rows(); ++r)
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) to(r, c) = matrix(r, c);
  return out;
}

}  // namespace

py::array_t<double> matrix_array(const Eigen::MatrixXd& matrix) { return matrix_copy(matrix); }
py::array_t<float> matrix_array(const Eigen::MatrixXf& matrix) { return matrix_copy(matrix); }

std::string shape_text(const py::array& array) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) s << (d ? ", " : "") << array.shape(d);
  s << (array.ndim() == 1 ? ",)" : ")");
  return s.str();
}

void check_array(const DoubleArray& array, const std::string& what, const std::vector<py::ssize_t>& sizes,
                 const std::string& expected) {
  bool fits = array.ndim() == static_cast<py::ssize_t>(sizes.size());
  for (size_t d = 0; fits && d < sizes.size(); ++d)
    fits = sizes[d] < 0 || array.shape(static_cast<py::ssize_t>(d)) == sizes[d];
  if (!fits) throw InputError(what + ": expected " + expected + ", found shape " + shape_text(array));
  const double* v = array.data();
  for (py::ssize_t i = 0; i < array.size(); ++i) {
    if (std::isfinite(v[i])) continue;
    std::ostringstream at;
    at << what << "[";
    py::ssize_t rest = i;
    std::vector<py::ssize_t> index(sizes.size());
    for (size_t d = sizes.size(); d-- > 0;) {
      index[d] = rest % array.shape(static_cast<py::ssize_t>(d));
      rest /= array.shape(static_cast<py::ssize_t>(d));
    }
    for (size_t d = 0; d < index.size(); ++d) at << (d ? ", " : "") << index[d];
    at << "]: expected a finite number, found " << v[i];
    throw InputError(at.str());
  }
}

}  // namespace synopsis::python
