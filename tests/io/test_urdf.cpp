// URDF with a cable sidecar (docs/urdf.md): our models round-trip through export-urdf and
// convert urdf with the same l, L, M, C, G; hand-written URDF reads as the model it describes;
// errors name the file, the line and the element.
#include <gtest/gtest.h>

#include <random>

#include "io_test_util.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/io/urdf.hpp"

namespace trispace {
namespace {

#define REQUIRE_URDF_READER() \
  if (!urdfReaderAvailable()) GTEST_SKIP() << "built without liburdfdom (Debian: liburdfdom-dev): URDF input is not built"

// The largest difference of l, L, M, C, G between two models of one robot at random states,
// relative to each term's largest entry (at least 1).
double largestDifference(const Model& a, const Model& b, int states, unsigned seed) {
  EXPECT_EQ(a.n, b.n);
  EXPECT_EQ(a.m, b.m);
  if (a.n != b.n || a.m != b.m) return INFINITY;
  std::mt19937 rng(seed);
  Data da(a), db(b);
  double worst = 0.0;
  auto diff = [&](const MatX& x, const MatX& y) {
    return (x - y).cwiseAbs().maxCoeff() / std::max(1.0, x.cwiseAbs().maxCoeff());
  };
  for (int s = 0; s < states; ++s) {
    const VecX q = test::randomState(rng, a), qdot = test::randomVector(rng, a.n, 1.0);
    updateModel(a, da, q, qdot);
    updateModel(b, db, q, qdot);
    worst = std::max({worst, diff(da.l, db.l), diff(da.L, db.L), diff(da.M, db.M), diff(da.C, db.C), diff(da.G, db.G)});
  }
  return worst;
}

Model roundTrip(const Model& model, const std::string& scratch) {
  const UrdfFiles files = modelToUrdf(model, "robot.cables.yaml");
  test::writeFile(scratch + "/robot.urdf", files.urdf);
  test::writeFile(scratch + "/robot.cables.yaml", files.sidecar);
  return loadUrdfModel(scratch + "/robot.urdf", scratch + "/robot.cables.yaml");
}

TEST(Urdf, ShippedAndGeneratedModelsRoundTrip) {
  REQUIRE_URDF_READER();
  std::vector<std::string> names = test::shippedModels();
  names.insert(names.end(), test::generatedModels().begin(), test::generatedModels().end());
  names.push_back("neck_8s");
  for (const std::string& name : names) {
    const Model model = loadModelYaml(test::shippedModelPath(name));
    const Model back = roundTrip(model, test::scratchDir("urdf_" + std::to_string(std::hash<std::string>{}(name))));
    const double worst = largestDifference(model, back, 6, 11);
    EXPECT_LE(worst, 1e-12) << name;
    std::cout << "[ urdf     ] " << name << ": largest relative difference in l, L, M, C, G " << worst << "\n";
    EXPECT_EQ(back.name, model.name);
    EXPECT_EQ(back.qInitial, model.qInitial) << name;
    EXPECT_EQ(back.qMin, model.qMin) << name;
    EXPECT_EQ(back.qMax, model.qMax) << name;
    EXPECT_EQ(back.activeDofs, model.activeDofs) << name;
    EXPECT_EQ(back.aMin, model.aMin) << name;
    EXPECT_EQ(back.aMax, model.aMax) << name;
    EXPECT_EQ(back.r, model.r) << name;
    ASSERT_EQ(back.numLinks(), model.numLinks()) << name;
    for (int k = 0; k < model.numLinks(); ++k) {
      EXPECT_EQ(back.links[k].name, model.links[k].name) << name;
      EXPECT_EQ(back.links[k].end, model.links[k].end) << name;
    }
  }
}

// Every joint type, on random models with cables and operational spaces.
TEST(Urdf, EveryJointTypeRoundTrips) {
  REQUIRE_URDF_READER();
  std::mt19937 rng(5);
  for (int type = 0; type < kJointTypeCount; ++type) {
    const Model model = test::randomModel(rng, 3, type);
    const Model back = roundTrip(model, test::scratchDir("urdf_type_" + std::to_string(type)));
    EXPECT_LE(largestDifference(model, back, 4, 3), 1e-12) << jointTypeName(static_cast<JointType>(type));
  }
}

// A URDF written by hand, as ROS users write them: rotated joint frames, a fixed tool link, a
// continuous joint, a root called world; the same robot in our YAML, written out by hand too.
const char* kHandUrdf = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="world"/>
  <joint name="shoulder" type="revolute">
    <parent link="world"/><child link="upper"/>
    <origin xyz="0 0 0.5" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="20" velocity="1"/>
  </joint>
  <link name="upper">
    <inertial><origin xyz="0.2 0 0" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="fore">
    <inertial><origin xyz="0.15 0 0" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="fore"/><child link="tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
)";

const char* kHandSidecar = R"(joints:
  shoulder: {q_initial: 0.2, actuated: true}
  elbow: {q_initial: -0.3}
cables:
  - name: c1
    f_min: 1
    f_max: 100
    attachments:
      - {link: world, location: [1, 0, 1]}
      - {link: tool, location: [0, 0.02, 0]}
  - name: c2
    f_min: 1
    f_max: 100
    attachments:
      - {link: world, location: [-1, 0.5, 0]}
      - {link: upper, location: [0.3, 0.01, 0]}
      - {link: fore, location: [0.1, 0.01, 0]}
operational_spaces:
  - {name: tip, type: position, link: tool, offset: [0.05, 0, 0]}
)";

// The URDF's frames turned into ours: the shoulder's frame is Rx(pi/2), so its z axis is our -y
// and the links' x stays x; the tool is merged into the forearm.
const char* kHandYaml = R"(name: arm
links:
  - name: upper
    parent: base
    joint: {type: R_AXIS, axis: [0, -1, 0], location: [0, 0, 0.5], q_initial: 0.2, q_min: -1, q_max: 1,
            actuated: true, effort_min: -20, effort_max: 20}
    mass: 2
    com: [0.2, 0, 0]
    inertia: {xx: 0.01, yy: 0.03, zz: 0.03}
  - name: fore
    parent: upper
    joint: {type: R_AXIS, axis: [0, -1, 0], location: [0.4, 0, 0], q_initial: -0.3}
    mass: 1.5
    com: [0.2, 0, 0]
    inertia: {xx: 0.003, yy: 0.0185, zz: 0.0185}
cables:
  - name: c1
    f_min: 1
    f_max: 100
    attachments:
      - {link: base, location: [1, 0, 1]}
      - {link: fore, location: [0.3, 0, 0.02]}
  - name: c2
    f_min: 1
    f_max: 100
    attachments:
      - {link: base, location: [-1, 0.5, 0]}
      - {link: upper, location: [0.3, 0, 0.01]}
      - {link: fore, location: [0.1, 0, 0.01]}
operational_spaces:
  - {name: tip, type: position, link: fore, offset: [0.35, 0, 0]}
)";

TEST(Urdf, HandWrittenUrdfReadsAsTheRobotItDescribes) {
  REQUIRE_URDF_READER();
  const std::string dir = test::scratchDir("urdf_hand");
  test::writeFile(dir + "/arm.urdf", kHandUrdf);
  test::writeFile(dir + "/arm.cables.yaml", kHandSidecar);
  const Model urdf = loadUrdfModel(dir + "/arm.urdf", dir + "/arm.cables.yaml");
  const Model yaml = parseModelYaml(kHandYaml, "arm.yaml");
  EXPECT_EQ(urdf.p, 1);
  EXPECT_EQ(urdf.tauMax, yaml.tauMax);
  EXPECT_EQ(urdf.qMin[1], -INFINITY);  // continuous
  EXPECT_LE(largestDifference(yaml, urdf, 8, 2), 1e-12);
  // Through the CLI: convert urdf writes a model that inspect reads.
  const test::CliResult r =
      test::runCli({"convert", "urdf", dir + "/arm.urdf", "--cables", dir + "/arm.cables.yaml", "-o", dir + "/arm.yaml"}, dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_LE(largestDifference(yaml, loadModelYaml(dir + "/arm.yaml"), 4, 2), 1e-12);
}

// A spherical joint as a ROS user writes it: three joints about their own z axes, their frames
// turned by rpy, through massless links. It reads as our S_EULER_XYZ; the ball's frame is turned
// by Rz(pi/2) against ours, so its cable point (0.1, 0.2, 0.3) is our (-0.2, 0.1, 0.3).
TEST(Urdf, TurnedChainThroughMasslessLinksIsOurJointType) {
  REQUIRE_URDF_READER();
  const std::string dir = test::scratchDir("urdf_turned_chain");
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"ball\">\n  <link name=\"world\"/>\n";
  const char* rpy[] = {"0 1.5707963267948966 0", "-1.5707963267948966 0 0", "0 -1.5707963267948966 0"};
  const char* links[] = {"world", "s1", "s2", "ball"};
  for (int k = 0; k < 3; ++k) {
    urdf += std::string("  <joint name=\"q") + std::to_string(k + 1) + "\" type=\"revolute\"><parent link=\"" + links[k] +
            "\"/><child link=\"" + links[k + 1] + "\"/><origin xyz=\"" + (k == 0 ? "0 0 1" : "0 0 0") + "\" rpy=\"" +
            rpy[k] + "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"0\" velocity=\"0\"/></joint>\n";
    if (k < 2) urdf += std::string("  <link name=\"") + links[k + 1] + "\"/>\n";
  }
  urdf += "  <link name=\"ball\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" "
          "iyz=\"0\" izz=\"0.01\"/></inertial></link>\n</robot>\n";
  const std::string cables = R"(cables:
  - {name: a, f_min: 0, f_max: 1, attachments: [{link: world, location: [1, 0, 0]}, {link: ball, location: [0.1, 0.2, 0.3]}]}
  - {name: b, f_min: 0, f_max: 1, attachments: [{link: world, location: [0, 1, 2]}, {link: ball, location: [0, 0, 0.1]}]}
)";
  const std::string ours = R"(name: ball
links:
  - name: ball
    parent: base
    joint: {type: S_EULER_XYZ, location: [0, 0, 1], q_min: [-1, -1, -1], q_max: [1, 1, 1]}
    mass: 1
    inertia: {xx: 0.01, yy: 0.01, zz: 0.01}
cables:
  - {name: a, f_min: 0, f_max: 1, attachments: [{link: base, location: [1, 0, 0]}, {link: ball, location: [-0.2, 0.1, 0.3]}]}
  - {name: b, f_min: 0, f_max: 1, attachments: [{link: base, location: [0, 1, 2]}, {link: ball, location: [0, 0, 0.1]}]}
)";
  test::writeFile(dir + "/ball.urdf", urdf);
  test::writeFile(dir + "/ball.cables.yaml", cables);
  const Model model = loadUrdfModel(dir + "/ball.urdf", dir + "/ball.cables.yaml");
  ASSERT_EQ(model.numLinks(), 1);
  EXPECT_EQ(model.links[0].joint.type, JointType::S_EULER_XYZ);
  EXPECT_LE(largestDifference(parseModelYaml(ours, "ball.yaml"), model, 6, 4), 1e-12);
}

// The BMArm written by hand in URDF, ROS style (tests/fixtures/urdf/), is models/bmarm.yaml.
TEST(Urdf, HandWrittenBmarmIsOurBmarm) {
  REQUIRE_URDF_READER();
  const std::string dir = std::string(TRISPACE_TEST_DIR) + "/fixtures/urdf";
  const Model urdf = loadUrdfModel(dir + "/bmarm.urdf", dir + "/bmarm.cables.yaml");
  const Model ours = loadModelYaml(test::shippedModelPath("bmarm"));
  const double worst = largestDifference(ours, urdf, 12, 21);
  std::cout << "[ urdf     ] hand-written BMArm vs models/bmarm.yaml: largest relative difference " << worst << "\n";
  EXPECT_LE(worst, 1e-12);
  EXPECT_EQ(urdf.name, "BMArm");
  ASSERT_EQ(urdf.numLinks(), 2);
  EXPECT_EQ(urdf.links[0].joint.type, JointType::S_EULER_XYZ);
  EXPECT_EQ(urdf.links[1].joint.type, JointType::R_X);
  EXPECT_EQ(urdf.qInitial, ours.qInitial);
  EXPECT_EQ(urdf.qMin, ours.qMin);
  EXPECT_EQ(urdf.fMax, ours.fMax);
  EXPECT_EQ(urdf.r, 3);
  for (int k = 0; k < 2; ++k) EXPECT_LT((urdf.links[k].end - ours.links[k].end).norm(), 1e-15);
}

// docs/urdf.md's sidecar example is a sidecar of the hand-written arm, so the documentation
// cannot drift from the reader.
TEST(Urdf, DocsSidecarExampleLoads) {
  REQUIRE_URDF_READER();
  const std::string doc = test::readFile(std::string(TRISPACE_SOURCE_DIR) + "/docs/urdf.md");
  const size_t a = doc.find("```yaml\n", doc.find("## The sidecar"));
  ASSERT_NE(a, std::string::npos);
  const std::string dir = test::scratchDir("urdf_docs");
  test::writeFile(dir + "/arm.urdf", kHandUrdf);
  test::writeFile(dir + "/arm.cables.yaml", doc.substr(a + 8, doc.find("```", a + 8) - a - 8));
  const Model model = loadUrdfModel(dir + "/arm.urdf", dir + "/arm.cables.yaml");
  EXPECT_EQ(model.p, 2);
  EXPECT_EQ(model.tauMin, Eigen::Vector2d(-20, -5));
  EXPECT_EQ(model.tauMax, Eigen::Vector2d(20, 8));
  EXPECT_EQ(model.links[0].end, Vec3(0.4, 0, 0));
  EXPECT_EQ(model.m, 1);
  EXPECT_EQ(model.r, 3);
}

TEST(Urdf, ExportUrdfWritesTheUrdfAndTheSidecar) {
  REQUIRE_URDF_READER();
  const std::string dir = test::scratchDir("urdf_export_cli");
  const test::CliResult r = test::runCli({"export-urdf", test::shippedModelPath("bmarm"), "-o", dir + "/bmarm.urdf"}, dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Model back = loadUrdfModel(dir + "/bmarm.urdf", dir + "/bmarm.cables.yaml");
  EXPECT_LE(largestDifference(loadModelYaml(test::shippedModelPath("bmarm")), back, 4, 9), 1e-12);
  // convert urdf finds the sidecar where export-urdf put it.
  const test::CliResult c = test::runCli({"convert", "urdf", dir + "/bmarm.urdf", "-o", dir + "/back.yaml"}, dir);
  ASSERT_EQ(c.exitCode, 0) << c.err;
  EXPECT_LE(largestDifference(loadModelYaml(test::shippedModelPath("bmarm")), loadModelYaml(dir + "/back.yaml"), 4, 9), 1e-12);
}

// liburdfdom's warnings (it says "material undefined" twice) come through UrdfOptions::warn once,
// at the line of the link they name, and nothing reaches standard error on the way; the CLI
// prints that one line.
TEST(Urdf, LiburdfdomWarningsAreOursOnceAndLocated) {
  REQUIRE_URDF_READER();
  const std::string fixture = std::string(TRISPACE_TEST_DIR) + "/fixtures/urdf";
  const std::string dir = test::scratchDir("urdf_warnings");
  std::string urdf = test::readFile(fixture + "/bmarm.urdf");
  const std::string geometry = "<geometry><cylinder radius=\"0.015\" length=\"0.367\"/></geometry>";
  ASSERT_NE(urdf.find(geometry), std::string::npos);
  urdf.insert(urdf.find(geometry) + geometry.size(), "\n      <material name=\"nosuch\"/>");
  test::writeFile(dir + "/arm.urdf", urdf);
  std::vector<std::string> warnings;
  const UrdfOptions options{[&](const std::string& w) { warnings.push_back(w); }};
  loadUrdfModel(dir + "/arm.urdf", fixture + "/bmarm.cables.yaml", options);
  const std::string expected = dir + "/arm.urdf:33: link 'upper_arm': liburdfdom: link 'upper_arm' material 'nosuch' undefined.";
  EXPECT_EQ(warnings, std::vector<std::string>{expected});
  const test::CliResult r =
      test::runCli({"convert", "urdf", dir + "/arm.urdf", "--cables", fixture + "/bmarm.cables.yaml", "-o", dir + "/arm.yaml"}, dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "trispace: warning: " + expected + "\n");
}

// Errors name the file, the line and the element (URDF) or the key (sidecar).
TEST(Urdf, ErrorsAreLocated) {
  REQUIRE_URDF_READER();
  const std::string dir = test::scratchDir("urdf_errors");
  auto expectError = [&](const std::string& urdf, const std::string& sidecar, const std::string& where,
                         const std::string& expected) {
    test::writeFile(dir + "/e.urdf", urdf);
    test::writeFile(dir + "/e.cables.yaml", sidecar);
    try {
      loadUrdfModel(dir + "/e.urdf", dir + "/e.cables.yaml");
      ADD_FAILURE() << "no error; expected " << expected;
    } catch (const ModelError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(dir + "/" + where, 0), 0u) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << what;
    }
  };
  auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  expectError(kHandUrdf, replaced(kHandSidecar, "q_initial: 0.2", "q_initial: 1.5"), "e.cables.yaml:2:",
              "joints.shoulder.q_initial: q_initial[0] = 1.500000 lies outside [q_min, q_max] = [-1.000000, 1.000000]");
  expectError(kHandUrdf, replaced(kHandSidecar, "link: tool,", "link: hand,"), "e.cables.yaml:10:",
              "cables[0].attachments[1].link: attachment on link 'hand', which does not exist");
  expectError(kHandUrdf, replaced(kHandSidecar, "elbow:", "wrist:"), "e.cables.yaml:3:", "no moving URDF joint 'wrist'");
  expectError(replaced(kHandUrdf, "<mass value=\"2\"/>", "<mass value=\"0\"/>"), kHandSidecar,
              "e.urdf:10: link 'upper': ", "a moving link needs a mass");
  expectError(replaced(kHandUrdf, "type=\"continuous\">", "type=\"continuous\">\n    <mimic joint=\"shoulder\"/>"),
              kHandSidecar, "e.urdf:14: joint 'elbow': ", "a mimic joint is not supported");
  expectError(replaced(kHandUrdf, "<link name=\"tool\">", "<link name=\"tool\">\n  <bad"), kHandSidecar, "e.urdf:",
              "malformed XML");
}

}  // namespace
}  // namespace trispace
