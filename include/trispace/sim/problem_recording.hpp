#pragma once
// Recorded problem sequences: every state the controller saw in a real (noisy) run and every QP
// it solved, as solved, so that benchmarks and tests can replay them (docs/performance.md).
//
// The file (little-endian, version 1):
//   header  "TRSPQPRC" (8 bytes), u32 version, u32 n, r, na, nv, neq, ninCapacity, thetaSize,
//           f64 Ts, the controller's qp::Settings (i32 maxIterations, f64 feasibilityTol,
//           dependencyTol, pdTol, i32 refinementSteps), u32 name length + name, f64 theta[]
//   steps   'S', i32 k, f64 t, u8 status, u8 hasProblem, u8 warmStart, f64 q[n], qdot[n],
//           x[r], xd[r], xdd[r], a[na]; with a problem: u32 nin, then H, c, Aeq, beq, lb, ub,
//           Ain (nin rows), bin, each as u8 (1: values follow, column-major; 0: the same as the
//           previous problem's) and its values
//   end     'E', u64 steps, u64 problems
// Blocks that did not change since the previous problem (H, the bounds, usually the hard rows)
// take one byte, so a file holds what changes: for the 8S neck (nv = 100, neq = 24) about 20 KB
// a step, the dense Aeq = [M -B]. In memory the unchanged blocks share storage the same way.
// Nothing assumes a layout of the problem: a controller that solves another QP records as well.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "trispace/qp/qp.hpp"
#include "trispace/sim/simulation.hpp"

namespace trispace {

// One QP as the controller solved it.
struct RecordedProblem {
  int step = 0;            // index into ProblemRecording::steps
  bool warmStart = false;  // the controller solved it warm: its previous QP step ended Ok
  int nin = 0;
  std::shared_ptr<const MatX> H, Aeq, Ain;  // Ain: exactly nin rows
  std::shared_ptr<const VecX> c, beq, lb, ub, bin;

  // Copies the values into `p` (sized for nv, neq and at least nin inequality rows).
  void copyTo(qp::Problem& p) const;
};

// One control step as the controller saw it.
struct RecordedStep {
  int k = 0;
  double t = 0.0;
  StepStatus status = StepStatus::Ok;
  VecX q, qdot;     // n: the estimates the controller was given
  Reference ref;    // the reference at t
  VecX a;           // na: the actuation the step returned
  int problem = -1;  // index into ProblemRecording::problems, -1 when the step solved no QP
};

struct ProblemRecording {
  std::string name;  // the experiment's
  double Ts = 0.0;   // control period
  int n = 0, r = 0, na = 0;
  int nv = 0, neq = 0, ninCapacity = 0;
  VecX theta;        // the run's parameters (constant over a run)
  qp::Settings qp;   // the controller's solver settings
  std::vector<RecordedStep> steps;
  std::vector<RecordedProblem> problems;

  // A problem and a solver sized like the controller's.
  qp::Problem makeProblem() const { return qp::Problem(nv, neq, ninCapacity); }
  qp::Solver makeSolver() const { return qp::Solver(nv, neq, ninCapacity, qp); }
};

// Streams the steps [firstStep, firstStep + count) of a run of `sim` (count < 0: to the end) to
// `out`, reading each QP from sim.controller().qpProblem(). Attach it to sim.run(theta, ...) with
// the same theta. Not for the real-time path: it allocates and writes as it goes.
class ProblemRecorder : public RunRecorder {
 public:
  // begin() throws ConfigError when the simulation's controller is not the tri-space one (a
  // baseline solves no QP of this form).
  ProblemRecorder(const Simulation& sim, const VecX& theta, std::ostream& out, std::string name = {},
                  int firstStep = 0, int count = -1);
  void begin(int plannedSteps) override;
  void record(const StepRecord& step) override;
  void end(int steps) override;
  void flush() override;
  int stepsWritten() const { return stepsWritten_; }
  int problemsWritten() const { return problemsWritten_; }

 private:
  const Simulation& sim_;
  const ReactiveController* controller_;  // null for a baseline
  VecX theta_;
  std::ostream& out_;
  std::string name_;
  int first_, count_;
  bool lastQpOk_ = false;
  Eigen::Index nv_ = 0, neq_ = 0;  // the formulation the header announced
  int stepsWritten_ = 0, problemsWritten_ = 0;
  Reference ref_;
  qp::Problem last_;  // the previous problem written, to tell unchanged blocks
  bool haveLast_ = false;
};

// Reads a recording; `source` names it in errors. Throws ConfigError naming the source, the byte
// offset and the field on a foreign, truncated or inconsistent file.
ProblemRecording readProblemRecording(std::istream& in, const std::string& source);
ProblemRecording readProblemRecording(const std::string& path);

// Runs `sim` once with theta and seed and returns the recording of steps
// [firstStep, firstStep + count), through the file format (in memory).
ProblemRecording recordRun(Simulation& sim, const VecX& theta, std::uint64_t seed, const std::string& name,
                           int firstStep = 0, int count = -1);

}  // namespace trispace
