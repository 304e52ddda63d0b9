// The two QP formulations of a control step (docs/controller.md, "The QP over the actuation"):
// the full QP over [qdd; a] of eq (25) and the reduced one over a alone, with qdd eliminated
// through the equations of motion, must have the same minimiser. Two controllers, one forced to
// each, are given the same noisy sequence of states and references, with and without the
// avoidance terms' soft objective and hard rows, and must return the same qdd and a at every step
// where both solved their QP. A wrong term in the reduced QP's H, c or hard rows (a sign, a
// missing (1 + beta), Phi's qdd part not mapped through P) shows up as a difference of the order
// of the actuation itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <Eigen/Eigenvalues>
#include <limits>
#include <random>

#include "support/controller_settings.hpp"
#include "support/random_models.hpp"
#include "trispace/control/controller.hpp"
#include "trispace/dynamics/dynamics.hpp"

namespace trispace {
namespace {

struct Variant {
  const char* name;
  double alpha, beta;
  bool avoid;
};

ControllerSettings settingsFor(const Model& model, const Variant& v, QpFormulation formulation) {
  ControllerSettings s = test::paperGains(model);
  if (v.avoid) test::enableHardAvoidance(s);
  s.qpFormulation = formulation;
  return s;
}

TEST(QpFormulation, FullAndReducedQpsHaveTheSameMinimiser) {
  const Variant variants[] = {{"plain", 1e-6, 0.0, false}, {"effort", 1e-3, 0.0, false}, {"avoiding", 1e-4, 1.0, true}};
  std::vector<std::string> robots = test::shippedModels();
  robots.push_back("generated/chain_n4");
  std::mt19937 rng(77);
  for (const auto& name : robots) {
    const Model model = loadModelYaml(test::shippedModelPath(name));
    for (const Variant& v : variants) {
      SCOPED_TRACE(name + " " + v.name);
      ReactiveController full(model, settingsFor(model, v, QpFormulation::Full));
      ReactiveController reduced(model, settingsFor(model, v, QpFormulation::Reduced));
      StepOutput outFull(model), outReduced(model);
      const VecX theta = ReactiveController::defaultTheta(model, v.alpha, v.beta);
      Data data(model);
      // A noisy walk from q_initial (warm starts carry over between steps, as in a run), kept
      // inside the joint range, with a reference a few millimetres from the pose.
      VecX q = model.qInitial, qd = VecX::Zero(model.n);
      const VecX span = model.qMax - model.qMin;
      int compared = 0, fellBack = 0, hardSteps = 0;
      double worstA = 0.0, worstQdd = 0.0, worstCond = 0.0, worstRatio = 0.0;
      for (int k = 0; k < 200; ++k) {
        for (int i = 0; i < model.n; ++i) {
          const double step = std::isfinite(span[i]) ? 0.01 * span[i] : 0.02;
          qd[i] = 0.8 * qd[i] + std::normal_distribution<double>(0.0, 0.05)(rng);
          q[i] += step * std::normal_distribution<double>(0.0, 1.0)(rng);
          if (std::isfinite(model.qMin[i])) q[i] = std::clamp(q[i], model.qMin[i] + 0.02 * span[i], model.qMax[i] - 0.02 * span[i]);
        }
        updateModel(model, data, q, qd);
        Reference ref(model.r);
        for (int i = 0; i < model.r; ++i) {
          ref.x[i] = data.x[i] + std::normal_distribution<double>(0.0, 0.003)(rng);
          ref.xd[i] = std::normal_distribution<double>(0.0, 0.01)(rng);
          ref.xdd[i] = std::normal_distribution<double>(0.0, 0.05)(rng);
        }
        const StepStatus sf = full.step(q, qd, ref, theta, 0.01, outFull);
        const StepStatus sr = reduced.step(q, qd, ref, theta, 0.01, outReduced);
        ASSERT_TRUE(full.usedFullQp());
        if (sf != StepStatus::Ok || sr != StepStatus::Ok) {
          // The same problem must not be solvable one way and not the other.
          EXPECT_EQ(stepStatusName(sf), std::string(stepStatusName(sr))) << "step " << k;
          continue;
        }
        if (reduced.usedFullQp()) {  // the reduced QP was refused: the comparison would be void
          ++fellBack;
          continue;
        }
        ++compared;
        if (outFull.hardRows > 0) ++hardSteps;
        EXPECT_EQ(outFull.hardRows, outReduced.hardRows) << "step " << k;
        // Each QP is solved to round-off on its active set, so the two minimisers may differ by
        // what rounding allows: a relative perturbation eps of the data moves the minimiser by up
        // to cond(H_r) eps. cond(H_r) is large where the actuation has a null space the effort
        // term alone decides (H_r's smallest eigenvalues are 2 alpha w): 1e10 for a generated
        // chain at alpha = 1e-6 (seen: at most 0.3 cond eps). A wrong term gives differences of
        // the order of a itself.
        const Eigen::SelfAdjointEigenSolver<MatX> eig(reduced.qpProblem().H, Eigen::EigenvaluesOnly);
        const double cond = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
        const double tol = 10.0 * cond * std::numeric_limits<double>::epsilon();
        const double aScale = std::max(1.0, outFull.a.lpNorm<Eigen::Infinity>());
        const double qddScale = std::max(1.0, outFull.qdd.lpNorm<Eigen::Infinity>());
        const double dA = (outFull.a - outReduced.a).lpNorm<Eigen::Infinity>() / aScale;
        const double dQdd = (outFull.qdd - outReduced.qdd).lpNorm<Eigen::Infinity>() / qddScale;
        worstA = std::max(worstA, dA);
        worstQdd = std::max(worstQdd, dQdd);
        worstCond = std::max(worstCond, cond);
        worstRatio = std::max(worstRatio, dA / (cond * std::numeric_limits<double>::epsilon()));
        EXPECT_LT(dA, tol) << "step " << k << ", cond(H_r) " << cond << ": a full " << outFull.a.transpose()
                           << " reduced " << outReduced.a.transpose();
        // qdd lies in the space the tracking terms weigh fully, far better conditioned.
        EXPECT_LT(dQdd, 1e-9) << "step " << k;
        EXPECT_NEAR(outFull.ga, outReduced.ga, 1e-6 * std::max(1.0, std::fabs(outFull.ga))) << "step " << k;
      }
      std::printf("[ qp formulation ] %-22s %-8s compared %3d steps (%3d with hard rows, %d fell back): "
                  "worst |da|/|a| %.1e (%.2f cond eps, cond(H_r) up to %.0e), |dqdd|/|qdd| %.1e\n",
                  name.c_str(), v.name, compared, hardSteps, fellBack, worstA, worstRatio, worstCond, worstQdd);
      EXPECT_GE(compared, 150);
    }
  }
}

TEST(QpFormulation, AutomaticChoosesFromTheSizes) {
  // The reduced QP for robots with few cables per dof, the full one for many (the 8S neck).
  for (const auto& [name, full] :
       std::vector<std::pair<std::string, bool>>{{"bmarm", false}, {"spiderarm", false}, {"generated/chain_n12", true}}) {
    const Model model = loadModelYaml(test::shippedModelPath(name));
    ReactiveController c(model, ControllerSettings{});
    StepOutput out(model);
    Data data(model);
    updateModel(model, data, model.qInitial, VecX::Zero(model.n));
    Reference ref(model.r);
    ref.x = data.x;
    c.step(model.qInitial, VecX::Zero(model.n), ref, ReactiveController::defaultTheta(model, 1e-3, 0.0), 0.01, out);
    ASSERT_EQ(out.status, StepStatus::Ok) << name;
    EXPECT_EQ(c.usedFullQp(), full) << name;
  }
}

}  // namespace
}  // namespace trispace
