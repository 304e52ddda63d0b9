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
#include "trispace/trajectory/trajectory.hpp"

namespace trispace {

struct FailureSettings {
  double maxError = 0.1;  // bound on ||e|| (true tracking error, m and rad mixed as in x)
  int maxQpFailures = 5;  // consecutive steps without a QP solution
};

struct RunSettings {
  double frequency = 100.0;  // Hz: the control rate
  double duration = 0.0;     // s; 0 = the trajectory's duration
  VecX q0, qdot0;            // initial state (empty: the model's q_initial, at rest)
  FailureSettings failure;
};

// Per-step record; row k is control step k at t = k / frequency.
struct RunLog {
  int rows = 0;
  VecX t;
  MatX xd, x, e;     // r columns: reference, true pose, true error (orientation rows: SO(3))
  MatX q, qdot;      // n: true state
  MatX qEst;         // n: the estimate the controller used
  MatX qdd, a;       // n and m + p: the controller's outputs
  VecX K, dmin;      // manipulability and smallest interference distance (NaN without the term)
  MatX pairDistance; // one column per interference pair (empty without the term)
  std::vector<StepStatus> status;
  VecX stepTimeUs;
  void resize(int steps, int r, int n, int na, int pairs);
  void truncate(int steps);
};

// The paper's Table II columns and the performance indices of eqs (40)-(42).
struct RunMetrics {
  VecX rmse;                         // per operational axis
  double avgCableForceNorm = 0.0;    // mean_k ||f_k||
  double avgDirectNorm = 0.0;        // mean_k ||tau_k|| (NaN when p = 0)
  double minManipulability = 0.0;
  double minDistance = 0.0;          // NaN without an interference term
  double stepMeanUs = 0, stepP50Us = 0, stepP99Us = 0, stepMaxUs = 0;
  int steps = 0;
  int qpFailures = 0;                // steps whose QP was not solved
  double PE = 0, PC = 0, PD = 0;     // ||E||_F, ||A_C||_F, ||A_D||_F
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

  // Runs the whole trajectory with parameters theta (eq 24) and the noise stream `seed`.
  // keepLog = false records only the metrics (what learning needs).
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
  StateEstimator estimator_;
  RunSettings run_;
  int steps_ = 0;
  Data truthData_;
  Reference ref_;
  StepOutput out_;
  VecX eTrue_, sqErr_, stepTimes_;
};

}  // namespace trispace
