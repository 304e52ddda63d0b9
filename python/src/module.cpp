// The Python module trispace._trispace (re-exported by the package trispace): the library as it
// is, with numpy arrays. Load-time errors keep the library's located messages.
#include "common.hpp"

PYBIND11_MODULE(_trispace, m) {
  namespace py = pybind11;
  m.doc() = "trispace: model, simulate and control redundantly actuated cable-driven robots (C++ core).";
  // ValueErrors, so `except ValueError` catches a bad file; the message names file, line and key.
  static py::exception<trispace::Error> error(m, "Error", PyExc_ValueError);
  static py::exception<trispace::ModelError> modelError(m, "ModelError", error.ptr());
  static py::exception<trispace::ConfigError> configError(m, "ConfigError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const trispace::ModelError& e) {
      modelError(e.what());
    } catch (const trispace::ConfigError& e) {
      configError(e.what());
    } catch (const trispace::Error& e) {
      error(e.what());
    }
  });
  error.attr("__doc__") = "A trispace load-time error (a ValueError): the message names the file, line and key.";
  modelError.attr("__doc__") = "A robot model that cannot be used (a ValueError).";
  configError.attr("__doc__") = "An experiment, setting or argument that cannot be used (a ValueError).";
  trispace::python::bindModel(m);
  trispace::python::bindTrajectories(m);
  trispace::python::bindController(m);
  trispace::python::bindExperiment(m);
  trispace::python::bindIdentification(m);
}
