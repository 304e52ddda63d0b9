// The controller under stress: 10^6 steps on random states, references and theta on the three
// shipped robots and a random link tree, including near-singular cable Jacobians (states anywhere
// in the joint range), states at and past the joint limits, huge and tiny gains, huge velocities,
// extreme theta and control periods, and NaN or inf in any one input. Every step must return a
// finite actuation within its bounds, allocate nothing (step() is noexcept: a throw would end the
// test), and its status must tell the truth:
//   - a non-finite input is InvalidInput, and InvalidInput comes only from such an input, an alpha
//     outside the QP's range or a state where M(q) is not positive definite;
//   - a QP status (infeasible, iteration limit, failed) only when the QP was given finite data;
//     a non-finite tracking target or avoidance term (e.g. a NaN manipulability gradient) is
//     NumericalFailure, never a QP failure;
//   - Ok: the equations of motion hold, and the QP's own (unclipped) actuation is within its bounds
//     to the solver's tolerance.
// The count of each status is printed. Under AddressSanitizer a tenth of the steps are run.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <random>

#include "support/alloc_counter.hpp"
#include "support/controller_settings.hpp"
#include "support/random_models.hpp"
#include "trispace/control/controller.hpp"
#include "trispace/io/model_io.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TRISPACE_STRESS_SCALE 10
#else
#define TRISPACE_STRESS_SCALE 1
#endif

namespace trispace {
namespace {

constexpr int kTotalSteps = 1000000 / TRISPACE_STRESS_SCALE;
constexpr int kStatuses = kStepStatusCount;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// What the step was given.
enum class Kind { Nominal, Anywhere, AtLimits, PastLimits, HugeVelocity, ExtremeTheta, ExtremePeriod, NonFinite, Count };
const char* kindName(Kind k) {
  static const char* names[] = {"nominal", "anywhere", "at limits", "past limits", "huge velocity",
                                "extreme theta", "extreme period", "non-finite"};
  return names[static_cast<int>(k)];
}

// Controllers of one robot: plain, with avoidance (soft and hard rows), huge gains, tiny gains.
std::vector<ControllerSettings> variants(const Model& model) {
  const ControllerSettings plain = test::paperGains(model);
  ControllerSettings avoiding = plain;
  test::enableHardAvoidance(avoiding);
  ControllerSettings huge = avoiding;
  huge.kp = VecX::Constant(model.r, 1e12);
  huge.kd = VecX::Constant(model.r, 1e6);
  ControllerSettings tiny = avoiding;
  tiny.kp = VecX::Constant(model.r, 1e-12);
  tiny.kd = VecX::Constant(model.r, 1e-12);
  return {plain, avoiding, huge, tiny};
}

struct Totals {
  std::array<long, kStatuses> status{};
  std::array<std::array<long, kStatuses>, static_cast<int>(Kind::Count)> byKind{};
  long steps = 0, allocations = 0, violations = 0;
  char firstViolation[512] = "";
};

#define STRESS_CHECK(condition, ...)                                                          \
  do {                                                                                        \
    if (!(condition)) {                                                                       \
      if (totals.violations++ == 0)                                                           \
        std::snprintf(totals.firstViolation, sizeof totals.firstViolation, __VA_ARGS__);      \
    }                                                                                         \
  } while (0)

void stress(const std::string& robot, const Model& model, int steps, std::mt19937& rng, Totals& totals) {
  std::vector<std::unique_ptr<ReactiveController>> controllers;
  for (const ControllerSettings& s : variants(model)) {
    try {
      controllers.push_back(std::make_unique<ReactiveController>(model, s));
    } catch (const ConfigError&) {
      // A random tree may have too few cables for the manipulability term: that variant is skipped.
    }
  }
  ASSERT_FALSE(controllers.empty()) << robot;
  const int n = model.n, na = model.m + model.p, r = model.r;
  std::vector<StepOutput> outs;
  for (size_t c = 0; c < controllers.size(); ++c) outs.emplace_back(model);
  VecX q(n), qdot(n), theta(n + 2), residual(n);
  Reference ref(r);
  std::uniform_real_distribution<double> u01(0.0, 1.0), u11(-1.0, 1.0);
  std::uniform_int_distribution<int> pickKind(0, static_cast<int>(Kind::Count) - 1);
  const double tolerance = 1e-8;

  for (int k = 0; k < steps; ++k) {
    const size_t c = static_cast<size_t>(k) % controllers.size();
    ReactiveController& controller = *controllers[c];
    StepOutput& out = outs[c];
    const Kind kind = static_cast<Kind>(pickKind(rng));
    // The state: near q_initial, anywhere in the range (singular L and K ~ 0 live there), on the
    // limits, or past them.
    for (int i = 0; i < n; ++i) {
      const double lo = std::isfinite(model.qMin[i]) ? model.qMin[i] : model.qInitial[i] - 2.0;
      const double hi = std::isfinite(model.qMax[i]) ? model.qMax[i] : model.qInitial[i] + 2.0;
      switch (kind) {
        case Kind::Anywhere: q[i] = lo + (hi - lo) * u01(rng); break;
        case Kind::AtLimits: q[i] = u01(rng) < 0.5 ? lo : hi; break;
        case Kind::PastLimits: q[i] = u01(rng) < 0.5 ? lo - 0.5 * u01(rng) : hi + 0.5 * u01(rng); break;
        default: q[i] = model.qInitial[i] + 0.05 * (hi - lo) * u11(rng);
      }
      qdot[i] = (kind == Kind::HugeVelocity ? std::pow(10.0, 3.0 + 200.0 * u01(rng)) : 0.5) * u11(rng);
    }
    // The reference: near the last pose (the controller's data after its previous step), or far.
    const VecX& lastPose = controller.data().x;
    const bool far = u01(rng) < 0.2;
    for (int i = 0; i < r; ++i) {
      const double base = std::isfinite(lastPose[i]) ? lastPose[i] : 0.0;
      ref.x[i] = base + (far ? 2.0 : 0.01) * u11(rng);
      ref.xd[i] = (far ? 5.0 : 0.05) * u11(rng);
      ref.xdd[i] = (far ? 50.0 : 0.5) * u11(rng);
    }
    // theta = [d; ln alpha; ln beta] and the period.
    for (int i = 0; i < n; ++i) theta[i] = (kind == Kind::ExtremeTheta ? 1e6 : 0.5) * u11(rng);
    theta[n] = kind == Kind::ExtremeTheta ? 60.0 * u11(rng) : std::log(1e-6) + u11(rng);
    theta[n + 1] = kind == Kind::ExtremeTheta ? (u01(rng) < 0.2 ? -kInf : 800.0 * u11(rng))
                                              : (u01(rng) < 0.3 ? -kInf : std::log(0.01) + u11(rng));
    double Ts = kind == Kind::ExtremePeriod ? std::pow(10.0, -12.0 + 15.0 * u01(rng)) : 0.01;
    // One non-finite value anywhere.
    if (kind == Kind::NonFinite) {
      const double bad = u01(rng) < 0.5 ? kNaN : (u01(rng) < 0.5 ? kInf : -kInf);
      const int where = std::uniform_int_distribution<int>(0, 5)(rng);
      auto poison = [&](VecX& v) { v[std::uniform_int_distribution<int>(0, static_cast<int>(v.size()) - 1)(rng)] = bad; };
      switch (where) {
        case 0: poison(q); break;
        case 1: poison(qdot); break;
        case 2: poison(ref.x); break;
        case 3: poison(ref.xd); break;
        case 4: poison(ref.xdd); break;
        default:
          // ln beta = -inf is a valid theta (avoidance off): poison it with NaN or +inf only.
          if (u01(rng) < 0.5) Ts = bad;
          else theta[std::uniform_int_distribution<int>(0, n + 1)(rng)] = bad == -kInf ? kNaN : bad;
      }
    }

    const test::AllocationScope scope;
    const StepStatus status = controller.step(q, qdot, ref, theta, Ts, out);
    totals.allocations += static_cast<long>(scope.count());
    ++totals.steps;
    ++totals.status[static_cast<int>(status)];
    ++totals.byKind[static_cast<int>(kind)][static_cast<int>(status)];

    const char* sname = stepStatusName(status);
    STRESS_CHECK(status == out.status, "%s step %d: returned %s, out.status %s", robot.c_str(), k, sname,
                 stepStatusName(out.status));
    STRESS_CHECK(out.a.allFinite() && out.qdd.allFinite(), "%s step %d (%s, %s): non-finite output", robot.c_str(), k,
                 kindName(kind), sname);
    bool inBounds = true;
    for (int i = 0; i < na; ++i) inBounds = inBounds && out.a[i] >= model.aMin[i] && out.a[i] <= model.aMax[i];
    STRESS_CHECK(inBounds, "%s step %d (%s, %s): actuation outside its bounds", robot.c_str(), k, kindName(kind), sname);

    const Data& d = controller.data();
    const bool inputFinite = kind != Kind::NonFinite;
    const double alpha = std::exp(theta[n]), beta = std::exp(theta[n + 1]);
    const bool alphaOk = theta[n + 1] < 700.0 && alpha >= 1e-12 * (1.0 + beta) && alpha <= 1e12;
    // M(q) is factorised only for inputs that pass the first check (before that Mllt holds nothing).
    auto modelOk = [&] { return d.M.allFinite() && d.x.allFinite() && d.Mllt.info() == Eigen::Success; };
    const bool qpDataFinite = controller.trackingAcceleration().allFinite() &&
                              controller.avoidingAcceleration().allFinite() && d.C.allFinite() && d.G.allFinite() &&
                              d.B.allFinite();
    switch (status) {
      case StepStatus::InvalidInput:
        STRESS_CHECK(!inputFinite || !alphaOk || !modelOk(), "%s step %d (%s): invalid_input for a valid input",
                     robot.c_str(), k, kindName(kind));
        break;
      case StepStatus::QpInfeasible:
      case StepStatus::QpMaxIterations:
      case StepStatus::QpFailed:
        STRESS_CHECK(inputFinite && qpDataFinite, "%s step %d (%s): %s although the QP was given non-finite data",
                     robot.c_str(), k, kindName(kind), sname);
        break;
      case StepStatus::NumericalFailure:
        STRESS_CHECK(inputFinite && !qpDataFinite, "%s step %d (%s): numerical_failure with every term finite",
                     robot.c_str(), k, kindName(kind));
        break;
      case StepStatus::Ok: {
        STRESS_CHECK(inputFinite, "%s step %d: ok for a non-finite input", robot.c_str(), k);
        // M qdd + C + G = B a, to round-off relative to the largest term.
        residual.noalias() = d.M * out.qdd;
        const double inertial = residual.norm();
        residual += d.C + d.G;
        residual.noalias() -= d.B * out.a;
        const double scale = std::max({1.0, inertial, d.C.norm(), d.G.norm(), (d.B.cwiseAbs() * out.a.cwiseAbs()).maxCoeff()});
        STRESS_CHECK(residual.norm() <= 1e-7 * scale, "%s step %d (%s): equations of motion off by %g (scale %g)",
                     robot.c_str(), k, kindName(kind), residual.norm(), scale);
        // The solver's own actuation, before clipping, is within the bounds to its tolerance.
        const auto z = controller.qpResult().z.tail(na);
        bool qpInBounds = true;
        for (int i = 0; i < na; ++i) {
          const double tol = tolerance * std::max(1.0, std::max(std::fabs(model.aMin[i]), std::fabs(model.aMax[i])));
          qpInBounds = qpInBounds && z[i] >= model.aMin[i] - tol && z[i] <= model.aMax[i] + tol;
        }
        STRESS_CHECK(qpInBounds, "%s step %d (%s): the QP's actuation is outside its bounds", robot.c_str(), k,
                     kindName(kind));
        break;
      }
    }
    // Non-finite inputs are InvalidInput, whatever else is wrong.
    STRESS_CHECK(inputFinite || status == StepStatus::InvalidInput, "%s step %d: %s for a non-finite input",
                 robot.c_str(), k, sname);
  }
}

void printTotals(const std::string& robot, const Totals& t) {
  std::printf("%-16s %8ld steps:", robot.c_str(), t.steps);
  for (int s = 0; s < kStatuses; ++s)
    std::printf(" %s %ld", stepStatusName(static_cast<StepStatus>(s)), t.status[static_cast<size_t>(s)]);
  std::printf("\n");
  for (int k = 0; k < static_cast<int>(Kind::Count); ++k) {
    std::printf("    %-15s", kindName(static_cast<Kind>(k)));
    for (int s = 0; s < kStatuses; ++s)
      std::printf(" %s %ld", stepStatusName(static_cast<StepStatus>(s)), t.byKind[static_cast<size_t>(k)][static_cast<size_t>(s)]);
    std::printf("\n");
  }
}

TEST(ControllerStress, AMillionRandomStepsAreBoundedFiniteAllocationFreeAndTruthful) {
  std::mt19937 modelRng(1601);
  std::vector<std::pair<std::string, Model>> robots;
  for (const auto& name : test::shippedModels()) robots.emplace_back(name, loadModelYaml(test::shippedModelPath(name)));
  robots.emplace_back("random tree", test::randomModel(modelRng, 5));
  const int perRobot = kTotalSteps / static_cast<int>(robots.size());
  Totals all;
  std::mt19937 rng(1602);
  for (const auto& [name, model] : robots) {
    Totals t;
    stress(name, model, perRobot, rng, t);
    printTotals(name, t);
    EXPECT_EQ(t.allocations, 0) << name;
    EXPECT_EQ(t.violations, 0) << name << ": " << t.firstViolation;
    all.steps += t.steps;
    for (int s = 0; s < kStatuses; ++s) all.status[static_cast<size_t>(s)] += t.status[static_cast<size_t>(s)];
    // Every kind of input reached the controller, and the common case is mostly solved.
    EXPECT_GT(t.status[static_cast<int>(StepStatus::Ok)], t.steps / 4) << name;
    EXPECT_GT(t.status[static_cast<int>(StepStatus::InvalidInput)], 0) << name;
  }
  EXPECT_EQ(all.steps, static_cast<long>(perRobot) * static_cast<long>(robots.size()));
  EXPECT_GE(all.steps * TRISPACE_STRESS_SCALE, 999996);
}

}  // namespace
}  // namespace trispace
