#pragma once
// One trajectory on the simulated robot (the paper's Algorithm 2 with the simulation mode of
// Section IV-D): at every control step, sense and estimate, evaluate the reference, run the
// reactive controller, record, and apply the actuation to the plant. A run stops early, and says
// why and when, if the tracking error passes its bound, the state becomes non-finite or the QP
// fails for too many consecutive steps; the log up to the failure is kept. It never throws.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trispace/control/controller.hpp"
#include "trispace/sim/estimation.hpp"
#include "trispace/sim/plant.hpp"
#include "trispace/sim/recorder.hpp"
#include "trispace/trajectory/trajectory.hpp"

namespace trispace {

struct FailureSettings {
  double maxError = 0.1;  // bound on ||e|| (true tracking error, m and rad mixed as in x)
  int maxQpFailures = 5;  // consecutive steps without a QP solution
};

// Why a run must stop at this step, or empty: a non-finite state, the tracking error past its
// bound, or too many consecutive QP failures.
std::string runFailure(const FailureSettings& settings, const VecX& q, const VecX& qdot, const VecX& e,
                       int consecutiveQpFailures, StepStatus status);

struct RunSettings {
  double frequency = 100.0;  // Hz: the control rate
  double duration = 0.0;     // s; 0 = the trajectory's duration
  VecX q0, qdot0;            // initial state (empty: the model's q_initial, at rest)
  FailureSettings failure;
};

struct RunResult {
  bool success = false;
  std::string failureReason;  // empty on success
  double failureTime = 0.0;   // s (NaN on success)
  RunMetrics metrics;
  RunLog log;
  double wallTimeS = 0.0;
};

// (step, total): called about a hundred times per run.
using ProgressCallback = std::function<void(int, int)>;

// Everything one run needs, built once and reused across runs (one per worker thread).
class Simulation {
 public:
  Simulation(std::shared_ptr<const Model> model, std::shared_ptr<const Trajectory> trajectory,
             const ControllerSettings& controller, const PlantSettings& plant, const SensingSettings& sensing,
             const RunSettings& run);

  // Runs the whole trajectory with parameters theta (eq 24) and the noise stream `seed`, handing
  // every step to `recorder` (none: only the metrics, what learning needs).
  RunResult run(const VecX& theta, std::uint64_t seed, RunRecorder* recorder,
                const ProgressCallback& progress = {});
  // The same with the log kept in memory in RunResult::log (keepLog = false: metrics only).
  RunResult run(const VecX& theta, std::uint64_t seed, bool keepLog = true, const ProgressCallback& progress = {});

  const Model& model() const { return *model_; }
  const Trajectory& trajectory() const { return *trajectory_; }
  const ReactiveController& controller() const { return controller_; }
  const RunSettings& settings() const { return run_; }
  int steps() const { return steps_; }

 private:
  std::shared_ptr<const Model> model_;
  std::shared_ptr<const Trajectory> trajectory_;
  ReactiveController controller_;
  Plant plant_;
  SensingSettings sensing_;
  Sensor sensor_;
  StateEstimator estimator_;
  RunSettings run_;
  int steps_ = 0;
  Data truthData_;
  Reference ref_;
  StepOutput out_;
  VecX eTrue_, lengths_, active_;
  MetricsAccumulator metrics_;
};

}  // namespace trispace
