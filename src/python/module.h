// module.h — the parts of the Python module `synopsis` and what they share.
//
// module.cpp creates the module and its exceptions and calls each bind_* function: clip.cpp (the
// Clip class, load, from_arrays), analysis.cpp (aspects, select), render.cpp (render,
// render_scene). Like the CLI, each function only turns Python arguments into a library request
// and the answer into Python objects; the library does the work, with the GIL released.
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <string>

#include "aspects/aspects.h"

namespace synopsis::python {

namespace py = pybind11;

void bind_clip(py::module_& m);
void bind_analysis(py::module_& m);
void bind_render(py::module_& m);

// The analysis keywords every function that analyses a clip takes: the CLI's analysis options
// (cli/clip_options.h AnalysisOptions). `weights` is None, a joint weights file's path, or the
// same JSON as a dict ({"Head": 2, "angles": {"LeftHand": 0}}). Needs the GIL.
struct AnalysisArgs {
  double rate;
  bool keep_reference_frame;
  bool smooth;
  double loess_bandwidth;
  int loess_degree;
  py::object weights;

  AspectOptions resolve() const;
};

// The keywords in AnalysisArgs' order, with the library's defaults, which are the CLI's.
#define SYNOPSIS_ANALYSIS_KEYWORDS                                                                                    \
  py::arg("rate") = AspectOptions{}.analysis_rate,                                                                    \
  py::arg("keep_reference_frame") = AspectOptions{}.keep_reference_frame, py::arg("smooth") = AspectOptions{}.smooth, \
  py::arg("loess_bandwidth") = AspectOptions{}.loess_bandwidth,                                                       \
  py::arg("loess_degree") = AspectOptions{}.loess_degree, py::arg("weights") = py::none()

// Text from files (joint names): bytes that are not UTF-8 show as U+FFFD.
py::str text(const std::string& s);

// A str or os.PathLike argument as the path text the library takes.
std::string path_text(const py::handle& path);

// Applies `threads` as --threads does (0 = all cores); InputError if negative.
void use_threads(int threads);

}  // namespace synopsis::python
