#pragma once
// Shared by the binding files of the Python module: argument conversion with messages a person
// can act on, and the handles that keep a Model alive for the objects built on it.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "trispace/control/controller.hpp"
#include "trispace/model/data.hpp"

namespace trispace::python {

namespace py = pybind11;

// Any sequence of real numbers (list, tuple, numpy array of any real dtype) as a vector of
// `size` entries (size < 0: any). Wrong types raise TypeError, wrong shapes ValueError, both
// naming the argument; finite = true also rejects NaN and infinity.
VecX toVector(py::handle value, const char* name, Eigen::Index size, bool finite = true);
// The same into an existing vector of the right size (no allocation for a float64 array); NaN is
// let through, for the real-time step to report as invalid_input.
void copyVector(py::handle value, const char* name, VecX& out);
// A 2-D array of `rows` x `cols` (either < 0: any).
MatX toMatrix(py::handle value, const char* name, Eigen::Index rows, Eigen::Index cols);
// A Python number as a double or an integer (a bool is not an integer here); TypeError naming
// the argument otherwise.
double toDouble(py::handle value, const std::string& name);
long long toInteger(py::handle value, const std::string& name);
// An optional vector: `fallback` when value is None.
VecX toVectorOr(py::handle value, const char* name, Eigen::Index size, const VecX& fallback);

// JSON (what the CLI writes) as Python dicts, lists and numbers; null stays None.
py::object fromJson(const nlohmann::json& value);

// A Python value (number, bool, string, sequence, numpy array or dict of these) as YAML flow
// text, for overrides and settings; `what` names it in a TypeError.
std::string toYaml(py::handle value, const std::string& what);

bool pathExists(const std::string& path);
[[noreturn]] void raiseFileNotFound(const std::string& message);
// Runs a loader; its error becomes FileNotFoundError, with the loader's own message, when `path`
// does not exist (every other load error stays a ModelError or ConfigError, both ValueErrors).
template <typename Load>
auto loadFrom(const std::string& path, Load load) -> decltype(load()) {
  try {
    return load();
  } catch (const Error& e) {
    if (!pathExists(path)) raiseFileNotFound(e.what());
    throw;
  }
}

// A Model shared by every Python object that uses it, with scratch buffers for the one-off
// computations of the Model class (a Controller or an Experiment has its own).
struct ModelHandle {
  std::shared_ptr<const Model> model;
  std::shared_ptr<Data> data;
  std::string path;
  explicit ModelHandle(std::shared_ptr<const Model> m, std::string source = "");
};

// A reactive controller and the buffers a step from Python is copied into (so a float64 state
// costs no allocation on the way in).
struct ControllerHandle {
  std::shared_ptr<ModelHandle> model;  // first: the controller holds a reference to the Model
  ReactiveController controller;
  VecX theta0;
  double frequency;
  VecX q, qdot, theta;
  Reference reference;
  StepOutput out;
  ControllerHandle(std::shared_ptr<ModelHandle> m, const ControllerSettings& settings, VecX theta0, double frequency);
};

// The progress argument of the long calls: None or False (no report), True (a text bar on
// stderr) or a callable. Returns None or a callable.
py::object progressCallable(py::handle progress, const std::string& label);

void bindModel(py::module_& m);
void bindTrajectories(py::module_& m);
void bindController(py::module_& m);
void bindExperiment(py::module_& m);
void bindIdentification(py::module_& m);

}  // namespace trispace::python
