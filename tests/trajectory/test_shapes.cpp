#include "trispace/trajectory/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <random>

#include "trajectory/support.hpp"

namespace trispace {
namespace {

using test::local;
using test::sample;
constexpr double kPi = std::numbers::pi;

double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int uniformInt(std::mt19937& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

StarParams randomStar(std::mt19937& rng) {
  StarParams p;
  p.frame = test::randomFrame(rng);
  p.radius = uniform(rng, 0.05, 1.0);
  p.firstVertexAngle = uniform(rng, -kPi, kPi);
  p.duration = uniform(rng, 2.0, 20.0);
  p.laps = uniformInt(rng, 1, 3);
  return p;
}
RectangleParams randomRectangle(std::mt19937& rng) {
  RectangleParams p;
  p.frame = test::randomFrame(rng);
  p.width = uniform(rng, 0.05, 1.0);
  p.height = uniform(rng, 0.05, 1.0);
  p.duration = uniform(rng, 2.0, 20.0);
  p.laps = uniformInt(rng, 1, 3);
  return p;
}
ToroidalParams randomToroidal(std::mt19937& rng) {
  ToroidalParams p;
  p.frame = test::randomFrame(rng);
  p.majorRadius = uniform(rng, 0.1, 1.0);
  p.minorRadius = uniform(rng, 0.01, 0.9) * p.majorRadius;
  p.turns = uniformInt(rng, 1, 10);
  p.laps = uniformInt(rng, 1, 2);
  p.duration = uniform(rng, 10.0, 40.0);
  return p;
}
SphericalHelixParams randomSphericalHelix(std::mt19937& rng) {
  SphericalHelixParams p;
  p.frame = test::randomFrame(rng);
  p.radius = uniform(rng, 0.05, 1.0);
  p.turns = uniform(rng, -8.0, 8.0);
  do {
    p.polarStart = uniform(rng, 0.0, kPi);
    p.polarEnd = uniform(rng, 0.0, kPi);
  } while (std::abs(p.polarEnd - p.polarStart) < 0.3);
  p.duration = uniform(rng, 5.0, 30.0);
  return p;
}
RoseParams randomRose(std::mt19937& rng) {
  RoseParams p;
  p.frame = test::randomFrame(rng);
  p.amplitude = uniform(rng, 0.05, 1.0);
  p.k = uniformInt(rng, 1, 7);
  p.laps = uniformInt(rng, 1, 2);
  p.duration = uniform(rng, 5.0, 30.0);
  return p;
}
CylindricalSineParams randomCylindricalSine(std::mt19937& rng) {
  CylindricalSineParams p;
  p.frame = test::randomFrame(rng);
  p.radius = uniform(rng, 0.05, 1.0);
  p.amplitude = uniform(rng, 0.01, 0.5);
  p.waves = uniformInt(rng, 1, 8);
  p.laps = uniformInt(rng, 1, 3);
  p.duration = uniform(rng, 5.0, 30.0);
  return p;
}

// One random instance of each shape, with the knots where its third derivative jumps.
struct Shape {
  std::string name;
  std::shared_ptr<const Trajectory> traj;
  std::vector<double> knots;
};
std::vector<Shape> randomShapes(std::mt19937& rng) {
  auto star = std::make_shared<Star>(randomStar(rng));
  auto rectangle = std::make_shared<Rectangle>(randomRectangle(rng));
  return {{"Star", star, star->spline().times()},
          {"Rectangle", rectangle, rectangle->spline().times()},
          {"Toroidal", std::make_shared<Toroidal>(randomToroidal(rng)), {}},
          {"SphericalHelix", std::make_shared<SphericalHelix>(randomSphericalHelix(rng)), {}},
          {"Rose", std::make_shared<Rose>(randomRose(rng)), {}},
          {"CylindricalSine", std::make_shared<CylindricalSine>(randomCylindricalSine(rng)), {}}};
}

std::vector<double> grid(double duration, int n = 2000) {
  std::vector<double> t(n + 1);
  for (int i = 0; i <= n; ++i) t[i] = duration * i / n;
  return t;
}

TEST(Shapes, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 20; ++trial)
    for (const Shape& s : randomShapes(rng))
      test::expectDerivativesMatchFiniteDifferences(
          *s.traj, test::randomTimesAwayFrom(rng, s.traj->duration(), 100, s.knots),
          s.name + " trial " + std::to_string(trial), test::shortestInterval(s.knots));
}

TEST(Shapes, StartAndEndAtRestAndHoldOutside) {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 10; ++trial)
    for (const Shape& s : randomShapes(rng)) {
      const double T = s.traj->duration();
      const auto start = sample(*s.traj, 0.0), end = sample(*s.traj, T);
      EXPECT_EQ(s.traj->dim(), 3);
      for (const auto& rest : {start, end}) {
        EXPECT_LT(rest.xd.norm(), 1e-12) << s.name;
        EXPECT_LT(rest.xdd.norm(), 1e-12) << s.name;
      }
      const auto before = sample(*s.traj, -1.0), after = sample(*s.traj, T + 1.0);
      EXPECT_LT((before.x - start.x).norm(), 1e-12) << s.name;
      EXPECT_LT((after.x - end.x).norm(), 1e-12) << s.name;
      EXPECT_TRUE(before.xd.isZero(0.0) && before.xdd.isZero(0.0) && after.xd.isZero(0.0) && after.xdd.isZero(0.0))
          << s.name;
    }
}

TEST(Star, VisitsItsFiveVerticesInPentagramOrderAndStaysInItsPlane) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 10; ++trial) {
    const Star star(randomStar(rng));
    const StarParams& p = star.params();
    const Eigen::Matrix<double, 3, 5> v = star.vertices();
    for (int i = 0; i < 5; ++i) {  // a regular pentagon of outer vertices, vertex 0 at firstVertexAngle
      const Eigen::Vector3d q = local(p.frame, v.col(i));
      EXPECT_NEAR(q.head<2>().norm(), p.radius, 1e-12);
      EXPECT_NEAR(q.z(), 0.0, 1e-12);
      EXPECT_NEAR(std::remainder(std::atan2(q.y(), q.x()) - p.firstVertexAngle - 2.0 * kPi * i / 5.0, 2.0 * kPi), 0.0, 1e-12);
    }
    const int edges = 5 * p.laps;
    for (int j = 0; j <= edges; ++j) {
      const auto s = sample(star, p.duration * j / edges);
      EXPECT_LT((s.x - v.col((2 * j) % 5)).norm(), 1e-12) << "visit " << j;
      EXPECT_LT(s.xd.norm(), 1e-12) << "rest at visit " << j;
    }
    for (const double t : grid(p.duration)) {
      const auto s = sample(star, t);
      EXPECT_NEAR(local(p.frame, s.x).z(), 0.0, 1e-12);
      // Each edge is a straight chord joining vertices two apart: at most radius from the centre.
      EXPECT_LE(local(p.frame, s.x).norm(), p.radius + 1e-12);
    }
  }
}

TEST(Rectangle, VisitsItsCornersAndStaysOnItsBoundary) {
  std::mt19937 rng(24);
  for (int trial = 0; trial < 10; ++trial) {
    const Rectangle rect(randomRectangle(rng));
    const RectangleParams& p = rect.params();
    const Eigen::Matrix<double, 3, 4> c = rect.corners();
    EXPECT_LT((local(p.frame, c.col(0)) - Eigen::Vector3d(-p.width / 2, -p.height / 2, 0)).norm(), 1e-12);
    EXPECT_LT((local(p.frame, c.col(1)) - Eigen::Vector3d(p.width / 2, -p.height / 2, 0)).norm(), 1e-12);
    double t = 0.0;
    const double lap = p.duration / p.laps, perimeter = 2.0 * (p.width + p.height);
    for (int j = 0; j <= 4 * p.laps; ++j) {
      const auto s = sample(rect, t);
      EXPECT_LT((s.x - c.col(j % 4)).norm(), 1e-12) << "corner visit " << j;
      EXPECT_LT(s.xd.norm(), 1e-12) << "rest at corner " << j;
      t += lap * (j % 2 == 0 ? p.width : p.height) / perimeter;
    }
    for (const double time : grid(p.duration)) {
      const Eigen::Vector3d q = local(p.frame, sample(rect, time).x);
      const double du = std::abs(std::abs(q.x()) - p.width / 2), dv = std::abs(std::abs(q.y()) - p.height / 2);
      EXPECT_NEAR(q.z(), 0.0, 1e-12);
      EXPECT_LT(std::min(du, dv), 1e-12) << "off the boundary at t = " << time;
      EXPECT_LE(std::abs(q.x()), p.width / 2 + 1e-12);
      EXPECT_LE(std::abs(q.y()), p.height / 2 + 1e-12);
    }
  }
}

TEST(Toroidal, StaysOnItsTorusAndWindsTheGivenTurns) {
  std::mt19937 rng(25);
  for (int trial = 0; trial < 10; ++trial) {
    const Toroidal torus(randomToroidal(rng));
    const ToroidalParams& p = torus.params();
    const double R = p.majorRadius, r = p.minorRadius;
    EXPECT_LT((local(p.frame, sample(torus, 0.0).x) - Eigen::Vector3d(R + r, 0, 0)).norm(), 1e-12);
    EXPECT_LT((sample(torus, p.duration).x - sample(torus, 0.0).x).norm(), 1e-12) << "closed";
    int downCrossings = 0;
    double previous = 0.0;
    for (const double t : grid(p.duration, 20000)) {
      const Eigen::Vector3d q = local(p.frame, sample(torus, t).x);
      EXPECT_NEAR(std::pow(q.head<2>().norm() - R, 2) + q.z() * q.z(), r * r, 1e-12);
      if (previous > 0.0 && q.z() <= 0.0) ++downCrossings;  // tube angle passes pi (mod 2 pi)
      previous = q.z();
    }
    EXPECT_EQ(downCrossings, p.turns * p.laps);
  }
}

TEST(SphericalHelix, StaysOnItsSphereFromPolarStartToPolarEnd) {
  std::mt19937 rng(26);
  for (int trial = 0; trial < 10; ++trial) {
    const SphericalHelix helix(randomSphericalHelix(rng));
    const SphericalHelixParams& p = helix.params();
    const Eigen::Vector3d start = local(p.frame, sample(helix, 0.0).x);
    EXPECT_LT((start - p.radius * Eigen::Vector3d(std::sin(p.polarStart), 0, std::cos(p.polarStart))).norm(), 1e-12);
    const Eigen::Vector3d end = local(p.frame, sample(helix, p.duration).x);
    EXPECT_NEAR(end.z(), p.radius * std::cos(p.polarEnd), 1e-12);
    const double direction = p.polarEnd > p.polarStart ? 1.0 : -1.0;
    double previousPolar = p.polarStart;
    for (const double t : grid(p.duration)) {
      const Eigen::Vector3d q = local(p.frame, sample(helix, t).x);
      EXPECT_NEAR(q.norm(), p.radius, 1e-12);
      const double polar = std::acos(std::clamp(q.z() / q.norm(), -1.0, 1.0));
      EXPECT_GE(direction * (polar - previousPolar), -1e-7) << "polar angle not monotonic at t = " << t;
      previousPolar = polar;
    }
  }
}

TEST(Rose, IsARhodoneaInItsPlaneStartingAtTheCentreWithItsPetals) {
  std::mt19937 rng(27);
  for (int trial = 0; trial < 14; ++trial) {
    RoseParams params = randomRose(rng);
    params.k = trial % 7 + 1;
    const Rose rose(params);
    const RoseParams& p = rose.params();
    EXPECT_EQ(rose.petals(), p.k % 2 == 1 ? p.k : 2 * p.k);
    EXPECT_LT((sample(rose, 0.0).x - p.frame.centre).norm(), 1e-12) << "starts at the centre";
    EXPECT_LT((sample(rose, p.duration).x - p.frame.centre).norm(), 1e-12) << "ends at the centre";
    int tips = 0;
    double r2 = 0.0, r1 = 0.0;  // the last two radii
    for (const double t : grid(p.duration, 40000)) {
      const Eigen::Vector3d q = local(p.frame, sample(rose, t).x);
      EXPECT_NEAR(q.z(), 0.0, 1e-12);
      const double r = q.head<2>().norm();
      // The point (r, phi) satisfies |r| = |A cos(k phi)|: the polar equation up to the sign of r.
      // (Its polar angle is ill-conditioned near the centre, so check only away from it.)
      if (r > 1e-3 * p.amplitude)
        EXPECT_NEAR(r, std::abs(p.amplitude * std::cos(p.k * std::atan2(q.y(), q.x()))), 1e-10);
      if (r1 > r2 && r1 >= r && r1 > 0.999 * p.amplitude) ++tips;
      r2 = r1;
      r1 = r;
    }
    EXPECT_EQ(tips, rose.petals() * p.laps) << "k = " << p.k;
  }
}

TEST(Rose, DefaultsAreTheSpiderArmFlower) {
  const Rose rose{RoseParams{}};
  EXPECT_EQ(rose.params().amplitude, 0.45);
  EXPECT_EQ(rose.duration(), 20.0);
  EXPECT_EQ(rose.petals(), 4);
  // Petal tips at +-A along u and v.
  double maxU = 0.0, maxV = 0.0;
  for (const double t : grid(20.0, 40000)) {
    const auto x = sample(rose, t).x;
    maxU = std::max(maxU, std::abs(x(0)));
    maxV = std::max(maxV, std::abs(x(1)));
  }
  EXPECT_NEAR(maxU, 0.45, 1e-6);
  EXPECT_NEAR(maxV, 0.45, 1e-6);
}

TEST(CylindricalSine, StaysOnItsCylinderAsASineOfTheAzimuth) {
  std::mt19937 rng(28);
  for (int trial = 0; trial < 10; ++trial) {
    const CylindricalSine wave(randomCylindricalSine(rng));
    const CylindricalSineParams& p = wave.params();
    EXPECT_LT((local(p.frame, sample(wave, 0.0).x) - Eigen::Vector3d(p.radius, 0, 0)).norm(), 1e-12);
    EXPECT_LT((sample(wave, p.duration).x - sample(wave, 0.0).x).norm(), 1e-12) << "closed";
    for (const double t : grid(p.duration)) {
      const Eigen::Vector3d q = local(p.frame, sample(wave, t).x);
      EXPECT_NEAR(q.head<2>().norm(), p.radius, 1e-12);
      EXPECT_NEAR(q.z(), p.amplitude * std::sin(p.waves * std::atan2(q.y(), q.x())), 1e-12);
    }
  }
}

TEST(ShapeFrame, FromNormalAndFromRotationGiveOrthonormalAxes) {
  const Eigen::Vector3d c(1, 2, 3);
  const ShapeFrame xz = ShapeFrame::fromNormal(c, Eigen::Vector3d(0, -2, 0));
  EXPECT_LT((xz.u - Eigen::Vector3d::UnitX()).norm(), 1e-15);  // the hint, world x
  EXPECT_LT((xz.w() - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  EXPECT_LT((xz.v - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  const ShapeFrame up = ShapeFrame::fromNormal(c, Eigen::Vector3d(1, 0, 0));  // hint along the normal
  EXPECT_LT((up.axes().transpose() * up.axes() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_LT((up.w() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  std::mt19937 rng(29);
  const Eigen::Matrix3d r = test::randomRotation(rng);
  EXPECT_LT((ShapeFrame::fromRotation(c, r).axes() - r).norm(), 1e-12);
  test::expectConfigError([&] { ShapeFrame::fromNormal(c, Eigen::Vector3d::Zero()); }, {"fromNormal", "non-zero"});
}

TEST(Shapes, AcceptNearlyOrthonormalAxesAndRejectOthers) {
  RoseParams p;
  p.frame.u = Eigen::Vector3d(0.7071, 0.7071, 0.0);  // as typed in an experiment file
  p.frame.v = Eigen::Vector3d(-0.7071, 0.7071, 0.0);
  const Rose rose(p);
  const Eigen::Matrix3d a = rose.frame().axes();
  EXPECT_LT((a.transpose() * a - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_EQ(rose.params().frame.u, rose.frame().u);  // params report the frame in use
  EXPECT_LT((rose.frame().w() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  p.frame.u = Eigen::Vector3d::UnitX();
  p.frame.v = Eigen::Vector3d(0.01, 1.0, 0.0);
  test::expectConfigError([&] { Rose{p}; }, {"Rose", "orthonormal", "u.v = 0.01"});
  StarParams s;
  s.frame.u = Eigen::Vector3d(2.0, 0.0, 0.0);
  test::expectConfigError([&] { Star{s}; }, {"Star", "orthonormal", "|u| = 2"});
  ToroidalParams t;
  t.frame.centre.x() = std::nan("");
  test::expectConfigError([&] { Toroidal{t}; }, {"Toroidal", "finite"});
}

TEST(Shapes, RejectBadParametersWithUsefulMessages) {
  using test::expectConfigError;
  StarParams star;
  star.radius = -0.1;
  expectConfigError([&] { Star{star}; }, {"Star", "radius", "positive", "m", "-0.1"});
  star = {};
  star.laps = 0;
  expectConfigError([&] { Star{star}; }, {"Star", "laps", "at least 1", "got 0"});
  RectangleParams rect;
  rect.height = 0.0;
  expectConfigError([&] { Rectangle{rect}; }, {"Rectangle", "height", "positive"});
  rect = {};
  rect.duration = std::nan("");
  expectConfigError([&] { Rectangle{rect}; }, {"Rectangle", "duration", "(s)", "nan"});
  ToroidalParams torus;
  torus.minorRadius = 0.0;
  expectConfigError([&] { Toroidal{torus}; }, {"Toroidal", "minorRadius"});
  torus.minorRadius = torus.majorRadius;
  expectConfigError([&] { Toroidal{torus}; }, {"Toroidal", "minorRadius", "less than majorRadius", "ring torus"});
  torus = {};
  torus.turns = 0;
  expectConfigError([&] { Toroidal{torus}; }, {"Toroidal", "turns", "at least 1"});
  SphericalHelixParams sphere;
  sphere.polarEnd = 4.0;
  expectConfigError([&] { SphericalHelix{sphere}; }, {"SphericalHelix", "polarEnd", "[0, pi]", "got 4"});
  sphere = {};
  sphere.polarEnd = sphere.polarStart;
  expectConfigError([&] { SphericalHelix{sphere}; }, {"SphericalHelix", "must differ"});
  sphere = {};
  sphere.duration = -1.0;
  expectConfigError([&] { SphericalHelix{sphere}; }, {"SphericalHelix", "duration"});
  RoseParams rose;
  rose.k = 0;
  expectConfigError([&] { Rose{rose}; }, {"Rose", "k", "at least 1"});
  rose = {};
  rose.amplitude = std::numeric_limits<double>::infinity();
  expectConfigError([&] { Rose{rose}; }, {"Rose", "amplitude", "inf"});
  CylindricalSineParams wave;
  wave.waves = -2;
  expectConfigError([&] { CylindricalSine{wave}; }, {"CylindricalSine", "waves", "got -2"});
}

}  // namespace
}  // namespace trispace
