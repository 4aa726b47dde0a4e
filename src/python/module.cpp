// module.cpp — the Python module `synopsis`: its exceptions, the shared keywords, its parts.
#include "python/module.h"

#include <Python.h>

#include "aspects/joint_weights.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis::python {

AspectOptions AnalysisArgs::resolve() const {
  AspectOptions out;
  out.analysis_rate = rate;
  out.keep_reference_frame = keep_reference_frame;
  out.smooth = smooth;
  out.loess_bandwidth = loess_bandwidth;
  out.loess_degree = loess_degree;
  // compute_aspects refuses a bad rate or bandwidth; the degree is checked by the CLI's flag
  // parser, so here.
  if (loess_degree != 1 && loess_degree != 2)
    throw InputError("loess_degree must be 1 or 2, not " + std::to_string(loess_degree));
  if (weights.is_none()) return out;
  if (py::hasattr(weights, "__fspath__") || py::isinstance<py::str>(weights)) {
    out.weight_overrides = read_joint_weight_overrides(path_text(weights));
  } else if (py::isinstance<py::dict>(weights)) {
    // The library reads the JSON a weights file holds, so a dict is that JSON.
    const std::string json = py::module_::import("json").attr("dumps")(weights).cast<std::string>();
    out.weight_overrides = parse_joint_weight_overrides("weights", json);
  } else {
    throw InputError("weights: expected None, a joint weights file's path or a dict such as {\"Head\": 2}");
  }
  return out;
}

py::str text(const std::string& s) {
  PyObject* decoded = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
  if (!decoded) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(decoded);
}

std::string path_text(const py::handle& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

void use_threads(int threads) {
  if (threads < 0) throw InputError("threads must be >= 0 (0 = all cores), not " + std::to_string(threads));
  set_thread_count(threads);
}

}  // namespace synopsis::python

namespace {

// Messages may quote a file's bytes: decoded as text() does, so that they never turn into a
// UnicodeDecodeError.
void raise(PyObject* type, const char* message) { PyErr_SetObject(type, synopsis::python::text(message).ptr()); }

}  // namespace

PYBIND11_MODULE(synopsis, m) {
  namespace py = pybind11;
  m.doc() =
      "Key poses of a motion clip and the picture that shows them (Assa et al., Action Synopsis, SIGGRAPH 2005).\n\n"
      "load() or Clip.from_arrays() give a Clip; aspects(), select() and render() analyse and draw it as the\n"
      "synopsis command line does, with the same defaults and the same answers (render's pixels are the bytes\n"
      "of the CLI's PNG). Bad input raises synopsis.InputError, a ValueError, with the CLI's one-line message.";
  m.attr("__version__") = SYNOPSIS_VERSION;
  // A ValueError, so `except ValueError` catches bad input; other failures are RuntimeError.
  static py::exception<synopsis::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const synopsis::InputError& e) {
      raise(input_error.ptr(), e.what());
    } catch (const synopsis::InternalError& e) {
      raise(PyExc_RuntimeError, e.what());
    }
  });
  synopsis::python::bind_clip(m);
  synopsis::python::bind_analysis(m);
  synopsis::python::bind_render(m);
}
