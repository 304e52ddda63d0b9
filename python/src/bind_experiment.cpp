// trispace.Experiment: load an experiment file (with overrides), simulate it and learn theta.
// The long calls release the GIL; progress reports take it back only to call Python.
#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>

#include "common.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/io/learn_io.hpp"
#include "trispace/io/run_io.hpp"

namespace trispace::python {

namespace {

using ExperimentPtr = std::shared_ptr<Experiment>;

// The result of one run, converted to Python objects once (while the GIL is held).
struct SimulationResult {
  bool success = false;
  py::object failureReason, failureTime;
  py::dict metrics, log;
  double wallTimeS = 0.0;
};

py::dict logDict(const Model& model, const RunLog& log) {
  const Eigen::Index k = log.rows;
  py::dict out;
  out["t"] = VecX(log.t.head(k));
  out["x_d"] = MatX(log.xd.topRows(k));
  out["x"] = MatX(log.x.topRows(k));
  out["e"] = MatX(log.e.topRows(k));
  out["q"] = MatX(log.q.topRows(k));
  out["qdot"] = MatX(log.qdot.topRows(k));
  out["q_est"] = MatX(log.qEst.topRows(k));
  out["qdd"] = MatX(log.qdd.topRows(k));
  out["a"] = MatX(log.a.topRows(k));
  out["f"] = MatX(log.a.topRows(k).leftCols(model.m));
  out["tau"] = MatX(log.a.topRows(k).rightCols(model.p));
  out["K"] = VecX(log.K.head(k));
  out["dmin"] = VecX(log.dmin.head(k));
  out["pair_distance"] = log.pairDistance.cols() > 0 ? MatX(log.pairDistance.topRows(k)) : MatX(k, 0);
  std::vector<std::string> status;
  for (Eigen::Index i = 0; i < k; ++i) status.push_back(stepStatusName(log.status[static_cast<size_t>(i)]));
  out["status"] = py::module_::import("numpy").attr("array")(status);
  out["step_time_us"] = VecX(log.stepTimeUs.head(k));
  return out;
}

// Calls a Python progress callable from a long call that runs without the GIL. A Python
// exception in it (or Ctrl-C) ends the call: the exception is kept and raised once the GIL is back.
class ProgressBridge {
 public:
  struct Stop {};
  explicit ProgressBridge(py::object callable) : callable_(std::move(callable)) {}

  // call(callable) runs with the GIL held (and only when there is a callable).
  template <typename Call>
  void report(Call call) {
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!callable_.is_none()) call(callable_);
    } catch (py::error_already_set&) {
      error_ = std::current_exception();
      throw Stop{};
    }
  }
  // With the GIL held: raises what stopped the call, and closes a progress bar.
  void finish(bool stopped) {
    if (!stopped && py::hasattr(callable_, "close")) callable_.attr("close")();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  py::object callable_;
  std::exception_ptr error_;
};

// Runs `work` without the GIL, reporting through `bridge`.
template <typename Work>
auto withoutGil(ProgressBridge& bridge, Work work) -> decltype(work()) {
  std::optional<decltype(work())> result;
  bool stopped = false;
  {
    py::gil_scoped_release release;
    try {
      result.emplace(work());
    } catch (const ProgressBridge::Stop&) {
      stopped = true;
    }
  }
  bridge.finish(stopped);
  return std::move(*result);
}

std::vector<std::string> overrideList(py::object overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (py::isinstance<py::dict>(overrides)) {
    for (auto item : py::reinterpret_borrow<py::dict>(overrides)) {
      if (!py::isinstance<py::str>(item.first))
        throw py::type_error("overrides: keys must be strings such as 'control.beta'");
      const std::string key = item.first.cast<std::string>();
      // A string is given as written (so "trajectory.type": "star" reads as in --set).
      const std::string value =
          py::isinstance<py::str>(item.second) ? item.second.cast<std::string>() : toYaml(item.second, key);
      out.push_back(key + "=" + value);
    }
    return out;
  }
  if (py::isinstance<py::str>(overrides))
    throw py::type_error("overrides: expected a dict {'control.beta': 0.01} or a list of 'key.path=value' strings");
  for (auto item : overrides) {
    if (!py::isinstance<py::str>(item)) throw py::type_error("overrides: a list must hold 'key.path=value' strings");
    out.push_back(item.cast<std::string>());
  }
  return out;
}

ExperimentPtr loadExperimentFile(const std::filesystem::path& file, py::object overrides) {
  const std::string path = file.string();
  const std::vector<std::string> list = overrideList(overrides);
  return std::make_shared<Experiment>(loadFrom(path, [&] { return loadExperiment(path, list); }));
}

// ln beta = -inf (beta = 0) switches the avoidance off, so infinities are let through; NaN is not.
VecX thetaOr(const Experiment& ex, py::object theta) {
  if (theta.is_none()) return ex.theta0;
  VecX v = toVector(theta, "theta", ex.model->n + 2, false);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (std::isnan(v[i])) throw py::value_error("theta[" + std::to_string(i) + "] is nan; expected a number");
  return v;
}

std::uint64_t seedOr(const Experiment& ex, py::object seed) {
  if (seed.is_none()) return ex.seed;
  const long long s = toInteger(seed, "seed");
  if (s < 0) throw py::value_error("seed: expected an integer >= 0");
  return static_cast<std::uint64_t>(s);
}

SimulationResult simulate(const ExperimentPtr& ex, py::object theta, py::object seed, py::object progress,
                          py::object output) {
  const VecX th = thetaOr(*ex, theta);
  const std::uint64_t s = seedOr(*ex, seed);
  const std::string dir = output.is_none() ? "" : py::str(output).cast<std::string>();
  ProgressBridge bridge(progressCallable(progress, "simulate " + ex->name));
  Simulation sim = ex->makeSimulation();
  const RunResult run = withoutGil(bridge, [&] {
    RunResult r =
        sim.run(th, s, true, [&](int done, int total) { bridge.report([&](const py::object& f) { f(done, total); }); });
    if (!dir.empty()) writeRunOutputs(dir, *ex, th, r);
    return r;
  });
  SimulationResult out;
  out.success = run.success;
  out.failureReason = run.success ? py::none() : py::object(py::str(run.failureReason));
  out.failureTime = run.success ? py::none() : py::object(py::float_(run.failureTime));
  out.metrics = fromJson(runSummary(*ex, th, run));
  out.log = logDict(*ex->model, run.log);
  out.wallTimeS = run.wallTimeS;
  return out;
}

py::object learn(const ExperimentPtr& ex, py::object jobs, py::object progress, py::object output) {
  // Each job holds a whole Simulation: a bound keeps a typo (jobs=10**6) from exhausting memory.
  const long long j = jobs.is_none() ? std::max(1u, std::thread::hardware_concurrency()) : toInteger(jobs, "jobs");
  if (j < 1 || j > 1024) throw py::value_error("jobs: expected an integer from 1 to 1024, got " + std::to_string(j));
  const std::string dir = output.is_none() ? "" : py::str(output).cast<std::string>();
  ProgressBridge bridge(progressCallable(progress, "learn " + ex->name));
  const nlohmann::json summary = withoutGil(bridge, [&] {
    const LearnOutputs outputs = learnAndCompare(*ex, static_cast<int>(j), [&](const LearningProgress& p) {
      bridge.report([&](const py::object& f) {
        f(p.evaluations, p.plannedEvaluations,
          py::dict(py::arg("iteration") = p.iteration, py::arg("iterations") = p.iterations,
                   py::arg("best_P") = p.bestP));
      });
    });
    if (!dir.empty()) writeLearnOutputs(dir, *ex, outputs);
    return learnSummary(*ex, outputs);
  });
  return fromJson(summary);
}

}  // namespace

void bindExperiment(py::module_& m) {
  py::class_<SimulationResult>(m, "SimulationResult", R"doc(
One run: success, failure_reason and failure_time (None on success), metrics (a dict, the
content of `trispace simulate`'s summary.json: rmse per axis, avg_cable_force_norm,
min_manipulability, performance P_E/P_C/P_D, ...), log (a dict of numpy arrays, one row per
control step: t, x_d, x, e, q, qdot, q_est, qdd, a, f, tau, K, dmin, pair_distance, status,
step_time_us) and wall_time_s.
)doc")
      .def_readonly("success", &SimulationResult::success)
      .def_readonly("failure_reason", &SimulationResult::failureReason)
      .def_readonly("failure_time", &SimulationResult::failureTime)
      .def_readonly("metrics", &SimulationResult::metrics)
      .def_readonly("log", &SimulationResult::log)
      .def_readonly("wall_time_s", &SimulationResult::wallTimeS)
      .def("__repr__", [](const SimulationResult& r) {
        return std::string("<trispace.SimulationResult ") +
               (r.success ? "success" : "FAILURE: " + r.failureReason.cast<std::string>()) + ", " +
               std::to_string(py::len(r.log["t"])) + " steps>";
      });

  py::class_<Experiment, ExperimentPtr>(m, "Experiment", R"doc(
An experiment: a model, an initial state, a trajectory, the controller and its parameters, the
plant and its sensing, a seed, and optionally how to learn theta (docs/experiment-format.md).

Experiment.load(path, overrides=None); then simulate() for one run and learn() to learn theta.
)doc")
      .def_static("load", &loadExperimentFile, py::arg("path"), py::arg("overrides") = py::none(), R"doc(
Read an experiment file. overrides: a dict {"control.beta": 0.01, "initial_state.q": [...]}
or a list of "key.path=value" strings, exactly the CLI's --set (a string value is read as
YAML, as --set reads it). Errors raise ConfigError (a ValueError) naming the file, line and key
(and the override that caused it); a missing file raises FileNotFoundError.
)doc")
      .def_readonly("name", &Experiment::name)
      .def_readonly("description", &Experiment::description)
      .def_readonly("path", &Experiment::sourcePath)
      .def_property_readonly("model", [](const Experiment& ex) { return std::make_shared<ModelHandle>(ex.model); })
      .def_property_readonly("trajectory",
                             [](const Experiment& ex) { return std::const_pointer_cast<Trajectory>(ex.trajectory); })
      .def_readonly("theta0", &Experiment::theta0, "[d_1..d_n, ln alpha, ln beta] (eq 24)")
      .def_readonly("seed", &Experiment::seed, "The noise stream of a run")
      .def_property_readonly(
          "frequency", [](const Experiment& ex) { return ex.run.frequency; }, "Control rate (Hz)")
      .def_property_readonly(
          "duration",
          [](const Experiment& ex) { return ex.run.duration > 0 ? ex.run.duration : ex.trajectory->duration(); },
          "Seconds simulated")
      .def_readonly("has_learning", &Experiment::hasLearning, "Whether the file has a learning section")
      .def(
          "with_trajectory",
          [](const Experiment& ex, std::shared_ptr<Trajectory> trajectory) {
            if (!trajectory) throw py::type_error("trajectory: expected a trispace.Trajectory, got None");
            if (trajectory->dim() != ex.model->r)
              throw py::value_error("trajectory: has dim " + std::to_string(trajectory->dim()) +
                                    " but the model's operational space has r = " + std::to_string(ex.model->r));
            auto copy = std::make_shared<Experiment>(ex);
            copy->trajectory = trajectory;
            return copy;
          },
          py::arg("trajectory"),
          "A copy of the experiment that tracks another trajectory (built in Python); the file's duration, if it "
          "sets one, is kept.")
      .def(
          "controller",
          [](const Experiment& ex) {
            return std::make_unique<ControllerHandle>(std::make_shared<ModelHandle>(ex.model), ex.controller, ex.theta0,
                                                      ex.run.frequency);
          },
          "A Controller with this experiment's control settings, theta0 and frequency.")
      .def("simulate", &simulate, py::arg("theta") = py::none(), py::arg("seed") = py::none(),
           py::arg("progress") = false, py::arg("output") = py::none(), R"doc(
One run of the trajectory on the simulated robot (what `trispace simulate` does) with theta
(default theta0) and the noise stream seed (default the file's). Returns a SimulationResult.
progress: True for a text bar on stderr, or a callable progress(step, steps). output: a
directory to write log.csv and summary.json into. The GIL is released while it runs, so
several runs can go in parallel from Python threads; Ctrl-C stops it.
)doc")
      .def("learn", &learn, py::arg("jobs") = py::none(), py::arg("progress") = false, py::arg("output") = py::none(),
           R"doc(
Learn theta over repetitions (what `trispace learn` does), with `jobs` parallel evaluations
(default: the number of cores), then run theta0 and theta* again. Returns the dict that
learn.json holds (theta0, theta_star, P0, P_star, the history, the evaluations, ...).
progress: True for a text bar, or a callable progress(evaluations, planned, info) with info a
dict of iteration, iterations and best_P. output: a directory for learn.json, iterations.csv,
before/ and after/. The GIL is released while it runs.
)doc")
      .def("__repr__", [](const Experiment& ex) {
        return "<trispace.Experiment '" + ex.name + "': model " + ex.model->name + ", " +
               std::to_string(ex.run.frequency) + " Hz>";
      });
}

}  // namespace trispace::python
