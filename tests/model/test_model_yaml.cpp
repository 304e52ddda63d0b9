// YAML model files: the shipped robots load with the paper's dimensions, a model round-trips
// through the writer, and every kind of bad file gets an error naming the file, line and key.
#include <gtest/gtest.h>

#include <regex>

#include "support/random_models.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace {
namespace {

const char* kGood = R"(name: two-link
links:
  - name: upper
    parent: base
    joint:
      type: S_EULER_XYZ
      q_initial: [0.1, 0, 0]
      q_min: [-1, -1, -1]
      q_max: [1, 1, 1]
    mass: 1.0
    com: [0, 0.1, 0]
    inertia: {xx: 0.01, yy: 0.001, zz: 0.01}
    end: [0, 0.3, 0]
  - name: lower
    parent: upper
    joint:
      type: R_X
      location: [0, 0.3, 0]
      q_initial: [0]
      q_min: [-1]
      q_max: [1]
    mass: 0.5
    inertia: {xx: 0.001, yy: 0.0001, zz: 0.001}
    end: [0, 0.2, 0]
cables:
  - name: c1
    f_min: 1
    f_max: 50
    attachments:
      - {link: base, location: [0.1, 0, 0.1]}
      - {link: upper, location: [0.02, 0.2, 0]}
  - name: c2
    f_min: 1
    f_max: 50
    attachments:
      - {link: base, location: [-0.1, 0, 0.1]}
      - {link: upper, location: [-0.02, 0.2, 0]}
      - {link: lower, location: [0, 0.1, 0]}
operational_spaces:
  - name: tip
    type: position
    link: lower
    offset: [0, 0.2, 0]
    axes: xyz
)";

// Replaces the first occurrence of `from` in the good model and returns the 1-based line where
// the replacement starts.
std::string mutate(const std::string& from, const std::string& to, int& line) {
  std::string text = kGood;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture does not contain: " << from;
  line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  text.replace(at, from.size(), to);
  return text;
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* key;      // the key path the message must name
  const char* message;  // a fragment of the explanation
  int lineOffset = 0;   // the error is reported this many lines below the replaced text
};

class BadModel : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadModel, NamesFileLineAndKey) {
  const BadCase& c = GetParam();
  int line = 0;
  const std::string text = mutate(c.from, c.to, line);
  try {
    parseModelYaml(text, "robot.yaml");
    FAIL() << "no error for " << c.name;
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("robot.yaml:" + std::to_string(line + c.lineOffset) + ":"), std::string::npos)
        << c.name << ": " << what;
    EXPECT_NE(what.find(c.key), std::string::npos) << c.name << ": " << what;
    EXPECT_NE(what.find(c.message), std::string::npos) << c.name << ": " << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    ModelFiles, BadModel,
    ::testing::Values(
        BadCase{"UnknownJointType", "type: R_X", "type: R_W", "links[1].joint.type", "unknown joint type 'R_W'"},
        BadCase{"NegativeMass", "mass: 0.5", "mass: -0.5", "links[1].mass", "positive"},
        BadCase{"MissingMass", "    mass: 0.5\n", "", "links[1]", "missing required key 'mass'", -8},
        BadCase{"InertiaNotPositiveDefinite", "inertia: {xx: 0.001, yy: 0.0001, zz: 0.001}",
                "inertia: {xx: 0.001, yy: 0.0001, zz: -0.001}", "links[1].inertia", "positive semi-definite"},
        BadCase{"AxisOnAFixedAxisJoint", "type: R_X", "type: R_X\n      axis: [0, 0, 1]", "links[1].joint.axis",
                "only an R_AXIS or P_AXIS joint has an axis", 1},
        BadCase{"RotationAxisMissing", "type: R_X", "type: R_AXIS", "links[1].joint", "missing required key 'axis'"},
        BadCase{"RotationAxisZero", "type: R_X", "type: R_AXIS\n      axis: [0, 0, 0]", "links[1].joint.axis",
                "must not be zero", 1},
        BadCase{"PulleyNotOnTheBase", "    attachments:\n      - {link: base, location: [-0.1, 0, 0.1]}",
                "    pulley: {radius: 0.05, entry: [0, 0, 1]}\n    attachments:\n      - {link: upper, location: [-0.1, 0, 0.1]}",
                "cables[1].attachments[0].link", "must be on 'base'", 2},
        BadCase{"PulleyRadiusZero", "    attachments:\n      - {link: base, location: [-0.1, 0, 0.1]}",
                "    pulley: {radius: 0, entry: [0, 0, 1]}\n    attachments:\n      - {link: base, location: [-0.1, 0, 0.1]}",
                "cables[1].pulley.radius", "positive"},
        BadCase{"InertiaNotSymmetric", "inertia: {xx: 0.01, yy: 0.001, zz: 0.01}",
                "inertia: [[0.01, 0.001, 0], [0, 0.001, 0], [0, 0, 0.01]]", "links[0].inertia", "symmetric"},
        BadCase{"AttachmentOnMissingLink", "{link: upper, location: [0.02, 0.2, 0]}",
                "{link: elbow, location: [0.02, 0.2, 0]}", "cables[0].attachments[1].link", "does not exist"},
        BadCase{"CableWithOneAttachment", "      - {link: upper, location: [0.02, 0.2, 0]}\n", "",
                "cables[0].attachments", "at least two attachments", -1},
        BadCase{"NegativeMinimumForce", "f_min: 1", "f_min: -1", "cables[0].f_min", ">= 0"},
        BadCase{"MinimumForceAboveMaximum", "f_min: 1", "f_min: 60", "cables[0].f_min", "above f_max"},
        BadCase{"JointLimitsInverted", "q_min: [-1]", "q_min: [2]", "links[1].joint.q_min", "above q_max"},
        BadCase{"NotANumber", "mass: 1.0", "mass: .nan", "links[0].mass", "finite"},
        BadCase{"InfiniteNumber", "com: [0, 0.1, 0]", "com: [0, .inf, 0]", "links[0].com[1]", "finite"},
        BadCase{"WrongVectorLength", "q_initial: [0.1, 0, 0]", "q_initial: [0.1, 0]", "links[0].joint.q_initial",
                "list of 3 numbers"},
        BadCase{"DuplicateLinkName", "  - name: lower", "  - name: upper", "links[1].name", "duplicate link name"},
        BadCase{"DuplicateCableName", "  - name: c2", "  - name: c1", "cables[1].name", "duplicate cable name"},
        BadCase{"UnknownKey", "mass: 0.5", "mas: 0.5", "links[1].mas", "unknown key 'mas'"},
        BadCase{"ParentDefinedLater", "parent: base", "parent: lower", "links[0].parent", "defined above"},
        BadCase{"UnknownOperationalType", "type: position", "type: velocity", "operational_spaces[0].type",
                "unknown operational space type"},
        BadCase{"BadAxes", "axes: xyz", "axes: xw", "operational_spaces[0].axes", "letters among x, y, z"},
        BadCase{"YamlSyntax", "    mass: 0.5\n", "    mass: [0.5\n", "", "YAML syntax error", 1}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(ModelYaml, GoodFixtureLoads) {
  const Model model = parseModelYaml(kGood, "robot.yaml");
  EXPECT_EQ(model.n, 4);
  EXPECT_EQ(model.m, 2);
  EXPECT_EQ(model.p, 0);
  EXPECT_EQ(model.r, 3);
  EXPECT_EQ(model.cables[1].attachments.size(), 3u);
}

// A point mass on a joint turning about its own centre of mass: no inertia along that direction.
// The model is a valid description (it loads); what needs M says which direction lacks inertia.
TEST(ModelYaml, SingularMassMatrixNamesTheJointDirection) {
  std::string text = kGood;
  const std::string from = "    mass: 0.5\n    inertia: {xx: 0.001, yy: 0.0001, zz: 0.001}";
  text.replace(text.find(from), from.size(), "    mass: 0.5\n    inertia: {xx: 0, yy: 0.0001, zz: 0.001}");
  const Model model = parseModelYaml(text, "robot.yaml");
  try {
    checkMassMatrix(model, model.qInitial);
    FAIL() << "M is singular at q_initial";
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mass matrix is singular at q = [0.1, 0, 0, 0]"), std::string::npos) << what;
    EXPECT_NE(what.find("1 joint direction moves no mass or inertia"), std::string::npos) << what;
    EXPECT_NE(what.find("[link 'lower' q4 (R_X rotation about x)]"), std::string::npos) << what;
  }
}

// Zero principal moments are fine where no joint turns the link about them: the lower link's
// elbow (R_X) turns it about x only, and its centre of mass is off that axis.
TEST(ModelYaml, SemiDefiniteInertiaLoadsWhenMStaysPositiveDefinite) {
  std::string text = kGood;
  const std::string from = "    mass: 0.5\n    inertia: {xx: 0.001, yy: 0.0001, zz: 0.001}";
  text.replace(text.find(from), from.size(), "    mass: 0.5\n    com: [0, 0.1, 0]\n    inertia: {xx: 0, yy: 0, zz: 0}");
  const Model model = parseModelYaml(text, "robot.yaml");
  EXPECT_EQ(model.links[1].inertia.norm(), 0.0);
}

TEST(ModelYaml, MissingFileNamesThePath) {
  try {
    loadModelYaml("/nonexistent/robot.yaml");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(ModelYaml, ShippedRobotsHaveThePapersDimensions) {
  struct Dims {
    const char* name;
    int n, m, p, r;
  };
  for (const Dims& d : {Dims{"bmarm", 4, 6, 0, 3}, Dims{"spiderarm", 12, 8, 6, 6}, Dims{"fastkit_planar", 7, 4, 4, 3}}) {
    const Model model = loadModelYaml(test::shippedModelPath(d.name));
    EXPECT_EQ(model.n, d.n) << d.name;
    EXPECT_EQ(model.m, d.m) << d.name;
    EXPECT_EQ(model.p, d.p) << d.name;
    EXPECT_EQ(model.r, d.r) << d.name;
    // r < n < m + p (the tri-space dimensions of the paper).
    EXPECT_LT(model.r, model.n);
    EXPECT_LT(model.n, model.m + model.p);
  }
}

TEST(ModelYaml, WriterRoundTrips) {
  std::mt19937 rng(9);
  std::vector<Model> models;
  for (const auto& name : test::shippedModels()) models.push_back(loadModelYaml(test::shippedModelPath(name)));
  for (int i = 0; i < 5; ++i) models.push_back(test::randomModel(rng, 5));
  for (int i = 0; i < 3; ++i) models.push_back(test::randomModel(rng, 5, -1, true, /*withPulleys=*/true));
  for (int type = 0; type < kJointTypeCount; ++type) models.push_back(test::randomModel(rng, 2, type));
  for (const Model& model : models) {
    const Model copy = parseModelYaml(modelToYaml(model), "copy.yaml");
    ASSERT_EQ(copy.n, model.n);
    ASSERT_EQ(copy.m, model.m);
    ASSERT_EQ(copy.r, model.r);
    Data a(model), b(copy);
    const VecX q = test::randomState(rng, model), qd = test::randomVector(rng, model.n, 1.0);
    updateModel(model, a, q, qd);
    updateModel(copy, b, q, qd);
    // The writer prints 17 significant digits; only a symmetrised inertia may differ in the last bit.
    EXPECT_LT((a.M - b.M).norm(), 1e-14 * a.M.norm());
    EXPECT_EQ((a.L - b.L).norm(), 0.0);
    EXPECT_EQ((a.x - b.x).norm(), 0.0);
    EXPECT_LT((a.C + a.G - b.C - b.G).norm(), 1e-13 * (1.0 + (a.C + a.G).norm()));
    EXPECT_EQ(copy.aMin, model.aMin);
    EXPECT_EQ(copy.qMax, model.qMax);
  }
}

}  // namespace
}  // namespace trispace
