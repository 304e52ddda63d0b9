// Uses the installed library: loads a shipped model (io, YAML: yaml-cpp linked through the
// installed package), evaluates the cable lengths and Jacobian at q_initial (kinematics), and
// checks the lengths against the model file's geometry by hand, the Jacobian against central
// differences.
// Usage: consumer models/bmarm.yaml
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "trispace/io/model_io.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/model/data.hpp"
#include "trispace/robots/sim/sim_robot.hpp"  // robots/sim/include/, installed into the same tree

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MODEL.yaml\n");
    return 2;
  }
  try {
    using namespace trispace;
    const Model model = loadModelYaml(argv[1]);
    Data data(model);
    const auto lengthsAt = [&](const VecX& q) {
      linkPoses(model, data, q);
      cableLengths(model, data);
      return VecX(data.l);
    };
    const VecX l = lengthsAt(model.qInitial);
    cableJacobian(model, data);
    const MatX L = data.L;

    int failures = 0;
    std::printf("consumer: %s: n=%d m=%d, cable lengths at q_initial:", argv[1], model.n, model.m);
    for (int i = 0; i < model.m; ++i) std::printf(" %.9f", l[i]);
    std::printf("\n");
    if (model.n != 4 || model.m != 6) {
      std::fprintf(stderr, "consumer: expected BMArm, n=4 and m=6\n");
      return 1;
    }
    // The same by hand: at q_initial = (0.18, 0, 0, -0.45) both joints turn about x only, so the
    // upper arm is Rx(0.18) and the lower arm Rx(0.18 - 0.45) at (0, 0.367, 0) in the upper arm.
    const auto rx = [](double a, Vec3 v) -> Vec3 { return Vec3(v.x(), std::cos(a) * v.y() - std::sin(a) * v.z(),
                                                       std::sin(a) * v.y() + std::cos(a) * v.z()); };
    const auto upper = [&](Vec3 p) -> Vec3 { return rx(0.18, p); };
    // (-> Vec3: a sum of two returned vectors would otherwise be an Eigen expression of temporaries)
    const auto lower = [&](Vec3 p) -> Vec3 { return rx(0.18, Vec3(0, 0.367, 0)) + rx(0.18 - 0.45, p); };
    const Vec3 expected[6][2] = {
        {Vec3(-0.106066, 0.021, -0.106066), upper(Vec3(-0.0248764, 0.2195, 1.8743851e-04))},
        {Vec3(-0.106066, 0.021, 0.106066), upper(Vec3(-0.0248764, 0.2545, 1.8743851e-04))},
        {Vec3(0.106066, 0.021, -0.106066), upper(Vec3(0.025124, 0.2195, 1.8743851e-04))},
        {Vec3(0.106066, 0.021, 0.106066), upper(Vec3(0.025124, 0.2545, 1.8743851e-04))},
        {Vec3(0.0, 0.021, 0.25), lower(Vec3(7.6133042e-08, 0.0705005, 0.0249999))},
        {Vec3(0.0, 0.021, -0.25), lower(Vec3(7.6133042e-08, 0.0705005, -0.0250003))}};
    for (int i = 0; i < 6; ++i) {
      const double byHand = (expected[i][1] - expected[i][0]).norm();
      if (!(std::abs(l[i] - byHand) < 1e-12))
        ++failures, std::fprintf(stderr, "consumer: cable %d: %.12f, by hand %.12f\n", i + 1, l[i], byHand);
    }
    // L = dl/dq against central differences (the consumer computes with the installed code only).
    const double h = 1e-6;
    double worst = 0;
    for (int j = 0; j < model.n; ++j) {
      VecX q = model.qInitial;
      q[j] += h;
      const VecX up = lengthsAt(q);
      q[j] -= 2 * h;
      const VecX down = lengthsAt(q);
      worst = std::max(worst, ((up - down) / (2 * h) - L.col(j)).cwiseAbs().maxCoeff());
    }
    std::printf("consumer: cable Jacobian against central differences: max error %.2e\n", worst);
    if (!(worst < 1e-6)) ++failures, std::fprintf(stderr, "consumer: the cable Jacobian disagrees\n");
    return failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
