// CASPR XML models, on our own fixtures (tests/fixtures/caspr/allkinds): every supported element
// maps to what docs/caspr.md says, and every kind of bad file gets an error naming the file, the
// line and the element.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>

#include "io_test_util.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/caspr.hpp"
#include "trispace/io/mjcf.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace {
namespace {

using test::casprFixtureDir;

std::string fixture(const std::string& kind) { return casprFixtureDir() + "/allkinds_" + kind + ".xml"; }

Model loadFixture(const CasprOptions& options = {}) {
  return loadCasprModel(fixture("bodies"), fixture("cables"), fixture("operational_spaces"), options);
}

// ---- what maps to what ----------------------------------------------------------------------

TEST(CasprFixture, EveryJointTypeMapsOneToOne) {
  const Model model = loadFixture();
  const std::vector<JointType> expected = {
      JointType::SPATIAL_EULER_XYZ, JointType::R_X,       JointType::R_Y,         JointType::R_Z,
      JointType::P_X,               JointType::P_Y,       JointType::P_Z,         JointType::PLANAR_XY,
      JointType::PLANAR_XZ,         JointType::PLANAR_YZ, JointType::S_EULER_XYZ, JointType::T_XYZ,
      JointType::UNIVERSAL_XY};
  ASSERT_EQ(model.numLinks(), 13);
  for (int k = 0; k < 13; ++k) EXPECT_EQ(model.links[k].joint.type, expected[k]) << "link " << k + 1;
  EXPECT_EQ(model.n, 29);
  EXPECT_EQ(model.m, 4);
  EXPECT_EQ(model.p, 4);
  EXPECT_EQ(model.r, 11);
  // The parent's <location> is the joint location in the parent frame.
  EXPECT_EQ(model.links[1].joint.location, Vec3(0, 0, 0.2));
  EXPECT_EQ(model.links[12].joint.location, Vec3(0, 0, 0.1));
  // Joint values, and infinite limits.
  EXPECT_EQ(model.links[0].joint.qInitial, (VecX(6) << 0.5, 0.5, 0.5, 0, 0, 0).finished());
  EXPECT_EQ(model.links[8].joint.qMin, Eigen::Vector3d(0.5, 0, -3.1416));
  EXPECT_EQ(model.links[3].joint.qMin[0], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(model.links[3].joint.qMax[0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(model.links[4].end, Vec3(0.1, 0, 0));
  EXPECT_EQ(model.links[7].com, Vec3(0, 0, 0.35));
  EXPECT_EQ(model.links[7].mass, 10.0);
}

// The joint types beyond the allkinds fixture, and a cable over a base pulley, in a model
// written here: each link is a 0.1 m rod on the previous one.
TEST(CasprFixture, MoreJointTypesAndPulleys) {
  struct Row {
    const char* type;
    const char* values;  // q_initial (q_min, q_max are -+4 each)
    JointType expected;
  };
  const std::vector<Row> rows = {
      {"U_XY", "0.1 0.2", JointType::U_XY},          {"U_XZ", "0.1 0.2", JointType::U_XZ},
      {"U_YZ", "0.1 0.2", JointType::U_YZ},          {"P_XY", "0.1 0.2", JointType::P_XY},
      {"P_XZ", "0.1 0.2", JointType::P_XZ},          {"P_YZ", "0.1 0.2", JointType::P_YZ},
      {"S_FIXED_XYZ", "0.1 0.2 0.3", JointType::S_FIXED_XYZ},
      {"R_AXIS", "0.4", JointType::R_AXIS},          {"P_AXIS", "0.3", JointType::P_AXIS},
      {"S_QUATERNION", "0.70710678118654752 0.70710678118654752 0 0", JointType::S_EULER_XYZ},
      {"SPATIAL_QUATERNION", "1 2 3 0.86602540378443865 0 0.5 0", JointType::SPATIAL_EULER_XYZ},
  };
  std::string bodies = "<bodies_system><links>\n";
  for (size_t k = 0; k < rows.size(); ++k) {
    const int nq = static_cast<int>(std::count(rows[k].values, rows[k].values + std::strlen(rows[k].values), ' ')) + 1;
    std::string lo, hi;
    for (int i = 0; i < nq; ++i) {
      lo += (i ? " " : "") + std::string("-4");
      hi += (i ? " " : "") + std::string("4");
    }
    bodies += "<link_rigid num=\"" + std::to_string(k + 1) + "\" name=\"l" + std::to_string(k + 1) + "\">\n<joint type=\"" +
              rows[k].type + "\" q_initial=\"" + rows[k].values + "\" q_min=\"" + lo + "\" q_max=\"" + hi + "\"" +
              (std::string(rows[k].type) == "R_AXIS" ? " axis=\"0 0 2\"" : "") +
              (std::string(rows[k].type) == "P_AXIS" ? " axis=\"0 3 4\"" : "") +
              "/>\n<physical><mass>1</mass><com_location>0.05 0 0</com_location><end_location>0.1 0 0</end_location>"
              "<inertia ref=\"com\"><Ixx>0.01</Ixx><Iyy>0.01</Iyy><Izz>0.01</Izz></inertia></physical>\n"
              "<parent><num>" + std::to_string(k) + "</num><location>" + (k ? "0.1 0 0" : "0 0 0") +
              "</location></parent></link_rigid>\n";
  }
  bodies += "</links></bodies_system>\n";
  const std::string cables = R"(<cables default_cable_set="s"><cable_set id="s">
<cable_ideal name="over pulley" attachment_reference="joint"><properties><force_min>1</force_min><force_max>10</force_max></properties>
<attachments><base_rotating_pulley><fixed_location>0 0 2</fixed_location><pulley_radius>0.05</pulley_radius>
<cable_entry_vector>0 0 3</cable_entry_vector></base_rotating_pulley>
<attachment><link>11</link><location>0.1 0 0</location></attachment></attachments></cable_ideal>
</cable_set></cables>
)";
  const std::string dir = test::scratchDir("caspr_more_kinds");
  test::writeFile(dir + "/more_bodies.xml", bodies);
  test::writeFile(dir + "/more_cables.xml", cables);
  const Model model = loadCasprModel(dir);
  ASSERT_EQ(model.numLinks(), static_cast<int>(rows.size()));
  for (size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(model.links[k].joint.type, rows[k].expected) << rows[k].type;
  EXPECT_EQ(model.n, 6 * 2 + 3 + 1 + 1 + 3 + 6);
  EXPECT_EQ(model.links[7].joint.axis, Vec3(0, 0, 1));
  // P_AXIS slides along its own axis, in the parent's frame, made unit length.
  EXPECT_LT((model.links[8].joint.axis - Vec3(0, 0.6, 0.8)).norm(), 1e-15);
  {
    Data data(model);
    VecX q = model.qInitial;
    linkPoses(model, data, q);
    const Vec3 before = data.o[8];
    q[model.linkFirstDof[8]] += 0.5;  // the P_AXIS link's coordinate
    linkPoses(model, data, q);
    EXPECT_LT((data.o[8] - before - 0.5 * data.R[7] * Vec3(0, 0.6, 0.8)).norm(), 1e-12);
  }
  // Quaternions (w, x, y, z) become XYZ Euler angles with no limits on the angles.
  EXPECT_LT((model.links[9].joint.qInitial - Vec3(M_PI / 2, 0, 0)).norm(), 1e-12);
  EXPECT_LT((model.links[10].joint.qInitial - (VecX(6) << 1, 2, 3, 0, M_PI / 3, 0).finished()).norm(), 1e-12);
  EXPECT_EQ(model.links[10].joint.qMin.head<3>(), Vec3::Constant(-4));
  EXPECT_EQ(model.links[10].joint.qMax[4], std::numeric_limits<double>::infinity());
  ASSERT_TRUE(model.cables[0].hasPulley);
  EXPECT_EQ(model.cables[0].pulley.radius, 0.05);
  EXPECT_EQ(model.cables[0].pulley.entry, Vec3(0, 0, 1));
  EXPECT_EQ(model.cables[0].attachments[0].link, 0);
  EXPECT_EQ(model.cables[0].attachments[0].location, Vec3(0, 0, 2));
  ASSERT_EQ(model.m, 1);
  // MJCF cannot follow a swivelling pulley: export refuses, naming the cable.
  try {
    modelToMjcf(model);
    ADD_FAILURE() << "a model with pulleys was exported to MJCF";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("cable 'over_pulley' leaves the base over a pulley"), std::string::npos) << e.what();
  }
  // The YAML form keeps all of it.
  const Model copy = parseModelYaml(modelToYaml(model), "copy.yaml");
  Data a(model), b(copy);
  updateCableKinematics(model, a, model.qInitial);
  updateCableKinematics(copy, b, copy.qInitial);
  EXPECT_EQ(a.l, b.l);
  EXPECT_EQ(a.L, b.L);
}

// A one-link model written here: its joint element's attributes and its cables' attachments.
Model oneLinkModel(const std::string& name, const std::string& joint, const std::vector<std::string>& attachments,
                   const CasprOptions& options = {}) {
  std::string cables = "<cables default_cable_set=\"s\"><cable_set id=\"s\">\n";
  for (const std::string& a : attachments)
    cables += "<cable_ideal name=\"c\" attachment_reference=\"joint\"><properties><force_min>1</force_min>"
              "<force_max>10</force_max></properties><attachments>" + a + "</attachments></cable_ideal>\n";
  cables += "</cable_set></cables>\n";
  const std::string dir = test::scratchDir("caspr_" + name);
  test::writeFile(dir + "/one_bodies.xml",
                  "<bodies_system><links><link_rigid num=\"1\" name=\"l1\">\n<joint " + joint +
                      "/>\n<physical><mass>1</mass><com_location>0.05 0 0</com_location><end_location>0.1 0 0"
                      "</end_location><inertia ref=\"com\"><Ixx>0.01</Ixx><Iyy>0.01</Iyy><Izz>0.01</Izz></inertia>"
                      "</physical>\n<parent><num>0</num><location>0 0 0</location></parent></link_rigid>\n"
                      "</links></bodies_system>\n");
  test::writeFile(dir + "/one_cables.xml", cables);
  return loadCasprModel(dir, options);
}

std::string point(int link, const std::string& location) {
  return "<attachment><link>" + std::to_string(link) + "</link><location>" + location + "</location></attachment>";
}

// docs/caspr.md called two readings guesses; CASPR's own lengths confirm both (SpiderBot_UR3's
// pulley set and R_AXIS agree with CASPR to 1e-12). These pin them so that a change is caught.
// cable_entry_vector e is the direction the cable runs in as it arrives at the pulley: a point
// almost straight ahead along e is reached over a small wrap, one behind over half a turn.
TEST(CasprReadings, CableEntryVectorIsTheDirectionTheCableArrivesIn) {
  const double r = 0.1, h = 1.0;
  auto lengthWithEntry = [&](const std::string& entry) {
    // The link's origin at B = (2r, 0, h); the pulley's entry point A at the origin.
    const Model model = oneLinkModel("entry" + std::to_string(entry.size()) + entry.substr(entry.size() - 2),
                                     "type=\"T_XYZ\" q_initial=\"0.2 0 1\" q_min=\"-3 -3 -3\" q_max=\"3 3 3\"",
                                     {"<base_rotating_pulley><fixed_location>0 0 0</fixed_location><pulley_radius>0.1"
                                      "</pulley_radius><cable_entry_vector>" + entry +
                                          "</cable_entry_vector></base_rotating_pulley>" + point(1, "0 0 0")});
    Data data(model);
    updateCableKinematics(model, data, model.qInitial);
    return data.l[0];
  };
  // Arriving upwards, the cable turns over the top of the pulley (centre (r, 0, 0)) by
  // pi - phi, phi = 2 atan(h / r), and runs on for r sin(phi) - h cos(phi).
  const double phi = 2.0 * std::atan(h / r);
  EXPECT_NEAR(lengthWithEntry("0 0 1"), r * (M_PI - phi) + r * std::sin(phi) - h * std::cos(phi), 1e-12);
  // Arriving downwards, it turns half a turn under the pulley and leaves straight up at x = 2r.
  EXPECT_NEAR(lengthWithEntry("0 0 -1"), M_PI * r + h, 1e-12);
}

// R_AXIS's axis attribute is the rotation axis in the parent's frame, right-handed, any length.
TEST(CasprReadings, RAxisTurnsAboutItsAxisInTheParentFrame) {
  const std::vector<std::string> cables = {point(0, "1 0 0.5") + point(1, "0.1 0 0"),
                                           point(0, "0 1 0.5") + point(1, "0.1 0.05 0"),
                                           point(0, "-1 -1 -0.5") + point(1, "0 0.1 0.02")};
  const Model axis = oneLinkModel("raxis", "type=\"R_AXIS\" axis=\"0 0 2\" q_initial=\"0.3\" q_min=\"-4\" q_max=\"4\"", cables);
  const Model down = oneLinkModel("raxis_down", "type=\"R_AXIS\" axis=\"0 0 -1\" q_initial=\"-0.3\" q_min=\"-4\" q_max=\"4\"", cables);
  const Model rz = oneLinkModel("rz", "type=\"R_Z\" q_initial=\"0.3\" q_min=\"-4\" q_max=\"4\"", cables);
  Data a(axis), b(down), c(rz);
  for (double q : {-1.0, 0.3, 2.0}) {
    updateCableKinematics(axis, a, VecX::Constant(1, q));
    updateCableKinematics(down, b, VecX::Constant(1, -q));
    updateCableKinematics(rz, c, VecX::Constant(1, q));
    EXPECT_LT((a.l - c.l).norm(), 1e-14) << q;
    EXPECT_LT((a.L - c.L).norm(), 1e-14) << q;
    EXPECT_LT((b.l - c.l).norm(), 1e-14) << q;
    EXPECT_LT((b.L + c.L).norm(), 1e-14) << q;
  }
}

// Writes the fixture file of this kind into dir with `from` (which must be there) replaced by `to`;
// returns the line `from` was on.
int writeChangedFixture(const std::string& kind, const std::string& from, const std::string& to, const std::string& dir) {
  std::string text = test::readFile(fixture(kind));
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return 0;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  text.replace(at, from.size(), to);
  test::writeFile(dir + "/allkinds_" + kind + ".xml", text);
  return line;
}

// <force_error> (Myorob_shoulder's cables) is read past with a located warning: CASPR does not
// use it to build the model, and the model is the same as without it.
TEST(CasprReadings, ElementsCasprIgnoresWarnAndChangeNothing) {
  const std::string dir = test::scratchDir("caspr_force_error");
  const int line = writeChangedFixture("cables", "<force_max>100</force_max>",
                                       "<force_max>100</force_max><force_error>0.5</force_error>", dir);
  std::vector<std::string> warnings;
  CasprOptions options;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  const Model with = loadCasprModel(fixture("bodies"), dir + "/allkinds_cables.xml", fixture("operational_spaces"), options);
  ASSERT_EQ(warnings.size(), 1u);
  const std::string prefix = dir + "/allkinds_cables.xml:" + std::to_string(line) +
                             ": cables/cable_set[1]/cable_ideal[1]/properties/force_error: <force_error> ignored: ";
  EXPECT_EQ(warnings[0].rfind(prefix, 0), 0u) << warnings[0];
  std::mt19937 rng(7);
  test::expectSameTerms(with, loadFixture(), rng, 3);
  // Through the CLI, the warning goes to standard error and the conversion goes on.
  const test::CliResult r = test::runCli({"convert", "caspr", "--bodies", fixture("bodies"), "--cables",
                                          dir + "/allkinds_cables.xml", "-o", dir + "/out.yaml"}, dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("trispace: warning: " + dir + "/allkinds_cables.xml:" + std::to_string(line)), std::string::npos) << r.err;
}

// convert and inspect agree: a CASPR model that starts outside its limits is refused by both,
// with the YAML reader's message (docs/model-format.md, *Joints*).
TEST(CasprReadings, QInitialOutsideLimitsIsRefusedByConvertAndInspectAlike) {
  const std::string dir = test::scratchDir("caspr_q_outside");
  const int line = writeChangedFixture("bodies", "q_initial=\"0.1\" q_min=\"-1.5\"", "q_initial=\"1.6\" q_min=\"-1.5\"", dir);
  test::writeFile(dir + "/allkinds_cables.xml", test::readFile(fixture("cables")));
  const std::string message = "q_initial[0] = 1.600000 lies outside [q_min, q_max] = [-1.500000, 1.500000]";
  const std::string where = dir + "/allkinds_bodies.xml:" + std::to_string(line) +
                            ": bodies_system/links/link_rigid[2]/joint@q_initial: " + message;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"convert", "caspr", dir, "-o", dir + "/out.yaml"}, std::vector<std::string>{"inspect", dir}}) {
    const test::CliResult r = test::runCli(args, dir);
    EXPECT_EQ(r.exitCode, 2) << args[0];
    EXPECT_NE(r.err.find(where), std::string::npos) << args[0] << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args[0];
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.yaml"));
  // The YAML reader says the same of the same joint.
  std::string yaml = modelToYaml(loadFixture());
  const std::string yamlFrom = "q_initial: [0.1";
  ASSERT_NE(yaml.find(yamlFrom), std::string::npos) << yaml.substr(0, 600);
  yaml.replace(yaml.find(yamlFrom), yamlFrom.size(), "q_initial: [1.6");
  test::writeFile(dir + "/model.yaml", yaml);
  const test::CliResult r = test::runCli({"inspect", dir + "/model.yaml"}, dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("links[1].joint.q_initial: " + message), std::string::npos) << r.err;
}

TEST(CasprFixture, ParentsKeepTheCasprNumbering) {
  const Model model = loadFixture();
  const std::vector<int> parents = {0, 1, 2, 3, 1, 5, 6, 0, 8, 9, 1, 11, 12};
  for (int k = 0; k < 13; ++k) EXPECT_EQ(model.links[k].parent, parents[k]) << "link " << k + 1;
}

TEST(CasprFixture, LinkAndCableNamesBecomeUniqueIdentifiers) {
  const Model model = loadFixture();
  const std::vector<std::string> links = {"platform", "upper_arm", "arm",   "arm_2",  "link5_2nd_slider",
                                          "base_link", "link7",    "mobile_base", "carriage", "slider_yz",
                                          "shoulder",  "gantry",   "wrist"};
  for (int k = 0; k < 13; ++k) EXPECT_EQ(model.links[k].name, links[k]);
  const std::vector<std::string> cables = {"cable_1", "through_three", "at_com", "cable_1_2"};
  for (int c = 0; c < 4; ++c) EXPECT_EQ(model.cables[c].name, cables[c]);
  EXPECT_EQ(model.opSpaces[0].name, "tip_xz");
  EXPECT_EQ(model.opSpaces[1].name, "platform_attitude");
}

TEST(CasprFixture, InertiaEntriesAreTensorEntriesAndJointReferencedOnesMoveToTheCom) {
  const Model model = loadFixture();
  Mat3 platform;
  platform << 0.5, 0.01, 0.02, 0.01, 0.6, 0.03, 0.02, 0.03, 0.7;
  EXPECT_EQ(model.links[0].inertia, platform);
  // Shoulder: ref="joint", mass 2, com (0, 0, 0.5), diag(0.6, 0.6, 0.1) about the joint
  // -> diag(0.6 - 2 * 0.25, 0.6 - 2 * 0.25, 0.1) = 0.1 I about the centre of mass.
  EXPECT_LT((model.links[10].inertia - 0.1 * Mat3::Identity()).norm(), 1e-15);
  // Wrist gives no products of inertia: they are zero.
  EXPECT_EQ(model.links[12].inertia, Eigen::Vector3d(0.001, 0.002, 0.003).asDiagonal().toDenseMatrix());
}

TEST(CasprFixture, ActuatedJointsGetTheDefaultSymmetricEffortBound) {
  const Model model = loadFixture();
  EXPECT_EQ(model.activeDofs, (std::vector<int>{8, 12, 13, 14}));  // R_Z of link 4, PLANAR_XY of link 8
  EXPECT_EQ(model.tauMax, VecX::Constant(4, CasprOptions{}.defaultEffortBound));
  EXPECT_EQ(model.tauMin, VecX::Constant(4, -CasprOptions{}.defaultEffortBound));
  EXPECT_EQ(CasprOptions{}.defaultEffortBound, 100.0);  // what docs/caspr.md says
  CasprOptions options;
  options.defaultEffortBound = 7.5;
  const Model bounded = loadFixture(options);
  EXPECT_EQ(bounded.tauMax, VecX::Constant(4, 7.5));
  EXPECT_EQ(bounded.aMin.tail(4), VecX::Constant(4, -7.5));
}

TEST(CasprFixture, CablesWithSeveralAttachmentsAndComReferences) {
  const Model model = loadFixture();
  const Cable& first = model.cables[0];
  EXPECT_EQ(first.fMin, 1.0);
  EXPECT_EQ(first.fMax, 100.0);
  ASSERT_EQ(first.attachments.size(), 2u);
  EXPECT_EQ(first.attachments[0].link, 0);
  EXPECT_EQ(first.attachments[0].location, Vec3(-1, 0, 2));
  EXPECT_EQ(first.attachments[1].link, 1);
  EXPECT_EQ(first.attachments[1].location, Vec3(-0.1, 0, 0.1));

  const Cable& three = model.cables[1];
  EXPECT_EQ(three.fMin, 2.5);
  ASSERT_EQ(three.attachments.size(), 3u);
  EXPECT_EQ(three.attachments[1].link, 2);
  EXPECT_EQ(three.attachments[2].link, 3);
  EXPECT_EQ(three.attachments[2].location, Vec3(0, 0.1, 0.01));

  // attachment_reference="com": link locations are shifted by the link's centre of mass; base
  // locations stay in the base frame.
  const Cable& com = model.cables[2];
  EXPECT_EQ(com.attachments[0].location, Vec3(0, 1, 2));
  EXPECT_EQ(com.attachments[1].link, 11);
  EXPECT_EQ(com.attachments[1].location, Vec3(0.01, 0.02, 0.03) + Vec3(0, 0, 0.5));
  const Cable& between = model.cables[3];
  EXPECT_EQ(between.attachments[0].location, Vec3(0, 0, 1.35));  // link 8, com (0, 0, 0.35)
  EXPECT_EQ(between.attachments[1].location, Vec3(0.05, 0, 0));  // link 9, com 0
}

TEST(CasprFixture, ChoosesANonDefaultCableSet) {
  CasprOptions options;
  options.cableSet = "single";
  const Model model = loadFixture(options);
  ASSERT_EQ(model.m, 1);
  EXPECT_EQ(model.cables[0].name, "only");
  EXPECT_EQ(model.cables[0].attachments[1].link, 13);
  EXPECT_EQ(model.cables[0].fMax, 10.0);
}

TEST(CasprFixture, OperationalSpacesOfEveryKind) {
  const Model model = loadFixture();
  ASSERT_EQ(model.opSpaces.size(), 3u);
  const OperationalSpace& tip = model.opSpaces[0];
  EXPECT_EQ(tip.kind, OpSpaceKind::Position);
  EXPECT_EQ(tip.link, 4);
  EXPECT_EQ(tip.offset, Vec3(0.1, 0, 0));
  EXPECT_EQ(tip.axes, (std::array<bool, 3>{true, false, true}));
  const OperationalSpace& attitude = model.opSpaces[1];
  EXPECT_EQ(attitude.kind, OpSpaceKind::Orientation);
  EXPECT_EQ(attitude.link, 1);
  EXPECT_EQ(attitude.offset, Vec3::Zero());
  const OperationalSpace& pose = model.opSpaces[2];
  EXPECT_EQ(pose.kind, OpSpaceKind::Pose);
  EXPECT_EQ(pose.link, 13);
  EXPECT_EQ(pose.offset, Vec3(0, 0, 0.04));
  EXPECT_EQ(pose.axes, (std::array<bool, 3>{true, true, true}));
  EXPECT_EQ(model.opRowStart, (std::vector<int>{0, 2, 5}));
}

TEST(CasprFixture, PoseWithSomePositionAxes) {
  CasprOptions options;
  options.opSet = "pose_yz";
  const Model model = loadFixture(options);
  ASSERT_EQ(model.opSpaces.size(), 1u);
  EXPECT_EQ(model.opSpaces[0].kind, OpSpaceKind::Pose);
  EXPECT_EQ(model.opSpaces[0].axes, (std::array<bool, 3>{false, true, true}));
  EXPECT_EQ(model.r, 5);
}

TEST(CasprFixture, PosesWithOnlyAnglesOrOnlyAxesAreOrientationOrPosition) {
  CasprOptions options;
  options.opSet = "reduced_poses";
  const Model model = loadFixture(options);
  ASSERT_EQ(model.opSpaces.size(), 3u);
  EXPECT_EQ(model.opSpaces[0].kind, OpSpaceKind::Orientation);
  EXPECT_EQ(model.opSpaces[1].kind, OpSpaceKind::Position);
  EXPECT_EQ(model.opSpaces[1].axes, (std::array<bool, 3>{true, true, false}));
  // No <offset> and no <axes>: the link origin, all three axes.
  EXPECT_EQ(model.opSpaces[2].offset, Vec3::Zero());
  EXPECT_EQ(model.opSpaces[2].axes, (std::array<bool, 3>{true, true, true}));
  EXPECT_EQ(model.r, 3 + 2 + 3);
}

TEST(CasprFixture, OperationalSpacesFileIsOptional) {
  const Model model = loadCasprModel(fixture("bodies"), fixture("cables"), "");
  EXPECT_EQ(model.r, 0);
  EXPECT_EQ(model.m, 4);
}

TEST(CasprFixture, ModelNameFromTheBodiesFileOrTheOptions) {
  EXPECT_EQ(loadFixture().name, "allkinds");
  CasprOptions options;
  options.name = "My Robot";
  EXPECT_EQ(loadFixture(options).name, "My Robot");
}

TEST(CasprFixture, DirectoryBodiesFileAndExplicitFilesGiveTheSameModel) {
  const CasprModelFiles files = findCasprModelFiles(casprFixtureDir());
  EXPECT_EQ(std::filesystem::path(files.bodies), std::filesystem::path(fixture("bodies")));
  EXPECT_EQ(std::filesystem::path(files.cables), std::filesystem::path(fixture("cables")));
  EXPECT_EQ(std::filesystem::path(files.opspace), std::filesystem::path(fixture("operational_spaces")));
  const std::string expected = modelToYaml(loadFixture());
  EXPECT_EQ(modelToYaml(loadCasprModel(casprFixtureDir())), expected);
  EXPECT_EQ(modelToYaml(loadCasprModel(fixture("bodies"), CasprOptions{})), expected);
  EXPECT_EQ(modelToYaml(loadModel(casprFixtureDir())), expected);
  EXPECT_EQ(modelToYaml(loadModel(casprFixtureDir(), "caspr")), expected);
}

TEST(CasprFixture, RoundTripsThroughOurYaml) {
  std::mt19937 rng(3);
  for (const char* set : {"all", "pose_yz", "reduced_poses"}) {
    CasprOptions options;
    options.opSet = set;
    const Model model = loadFixture(options);
    test::expectSameTerms(model, parseModelYaml(modelToYaml(model), "copy.yaml"), rng, 5);
  }
}

// ---- trajectories ---------------------------------------------------------------------------

TEST(CasprTrajectories, AbsoluteAndRelativeTimesAndOmittedDerivatives) {
  const auto trajs = loadCasprOperationalTrajectories(fixture("trajectories"), 3);
  // Joint trajectories and the linear spline are not returned.
  ASSERT_EQ(trajs.size(), 2u);
  const CasprTrajectory& a = trajs[0];
  EXPECT_EQ(a.id, "absolute_move");
  EXPECT_EQ(a.times, (std::vector<double>{0.0, 1.5, 4.0}));
  EXPECT_EQ(a.timeStep, 0.005);
  ASSERT_EQ(a.y.rows(), 3);
  ASSERT_EQ(a.y.cols(), 3);
  EXPECT_EQ(a.y.row(1), Eigen::RowVector3d(0.2, 0.3, 0.4));
  EXPECT_EQ(a.ydot.row(1), Eigen::RowVector3d(0.1, 0.0, -0.1));
  EXPECT_EQ(a.yddot.row(1), Eigen::RowVector3d(0.0, 0.5, 0.0));

  const CasprTrajectory& r = trajs[1];
  EXPECT_EQ(r.id, "relative_move");
  // Relative: each time is the duration of the segment ending at that point.
  EXPECT_EQ(r.times, (std::vector<double>{0.0, 2.0, 2.5}));
  EXPECT_EQ(r.y.row(2), Eigen::RowVector3d(1, 3, 4));
  EXPECT_EQ(r.ydot.row(0), Eigen::RowVector3d::Zero());
  EXPECT_EQ(r.ydot.row(1), Eigen::RowVector3d(0.5, 0, 0));
  EXPECT_EQ(r.yddot.row(1), Eigen::RowVector3d::Zero());
  EXPECT_EQ(r.ydot.row(2), Eigen::RowVector3d::Zero());
  EXPECT_EQ(r.yddot.row(2), Eigen::RowVector3d(0, 0, 1));
}

TEST(CasprTrajectories, OneById) {
  const CasprTrajectory r = loadCasprOperationalTrajectory(fixture("trajectories"), "relative_move");
  EXPECT_EQ(r.times.back(), 2.5);
  // Without an expected dimension, the first point's <y> sets it.
  EXPECT_EQ(r.y.cols(), 3);
}

void expectError(const std::function<void()>& load, const std::vector<std::string>& fragments) {
  try {
    load();
    ADD_FAILURE() << "no error";
  } catch (const ModelError& e) {
    for (const auto& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what() << "\n  lacks: " << f;
  }
}

TEST(CasprTrajectories, UnknownIdOrUnsupportedKindSaysWhatCanBeUsed) {
  const std::string file = fixture("trajectories");
  expectError([&] { loadCasprOperationalTrajectory(file, "nope"); },
              {file + ":4:", "no operational trajectory 'nope'", "absolute_move, relative_move"});
  expectError([&] { loadCasprOperationalTrajectory(file, "lines"); },
              {file + ":37:", "trajectories/operational_trajectories/linear_spline_trajectory",
               "is a <linear_spline_trajectory>", "absolute_move, relative_move"});
}

// ---- errors ---------------------------------------------------------------------------------

// A change to one fixture file, the options to load with, and what the error must say.
struct BadCase {
  const char* name;
  const char* file;  // bodies, cables, operational_spaces or trajectories
  const char* from;  // replaced (first occurrence) by `to`; from == to marks a line only
  const char* to;
  const char* path;     // the element path the message must name
  const char* message;  // a fragment of the explanation
  int lineOffset = 0;   // the error is reported this many lines below the replaced text
  const char* cableSet = "";
  const char* opSet = "";
  const char* also = "";  // another fragment (for example the alternatives offered)
};

class BadCaspr : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadCaspr, NamesFileLineAndElement) {
  const BadCase& c = GetParam();
  const std::string dir = test::scratchDir(std::string("bad_") + c.name);
  int line = 0;
  for (const char* kind : {"bodies", "cables", "operational_spaces", "trajectories"}) {
    std::string text = test::readFile(fixture(kind));
    if (std::string(kind) == c.file) {
      const size_t at = text.find(c.from);
      ASSERT_NE(at, std::string::npos) << "fixture does not contain: " << c.from;
      line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
      text.replace(at, std::string(c.from).size(), c.to);
    }
    test::writeFile(dir + "/allkinds_" + kind + ".xml", text);
  }
  const std::string file = dir + "/allkinds_" + c.file + ".xml";
  CasprOptions options;
  options.cableSet = c.cableSet;
  options.opSet = c.opSet;
  try {
    if (std::string(c.file) == "trajectories") loadCasprOperationalTrajectories(file, 3);
    else loadCasprModel(dir, options);
    FAIL() << "no error for " << c.name;
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file + ":" + std::to_string(line + c.lineOffset) + ":"), std::string::npos)
        << c.name << ": " << what;
    EXPECT_NE(what.find(c.path), std::string::npos) << c.name << ": " << what;
    EXPECT_NE(what.find(c.message), std::string::npos) << c.name << ": " << what;
    EXPECT_NE(what.find(c.also), std::string::npos) << c.name << ": " << what;
    EXPECT_EQ(e.where().file, file);
    EXPECT_EQ(e.where().line, line + c.lineOffset);
  }
}

constexpr const char* kLink3 = "bodies_system/links/link_rigid[3]";
constexpr const char* kCable1 = "cables/cable_set[1]/cable_ideal[1]";

INSTANTIATE_TEST_SUITE_P(
    CasprFiles, BadCaspr,
    ::testing::Values(
        // Malformed XML: tinyxml2's line and the element it was in.
        BadCase{"MalformedXml", "bodies", "<mass>0.8</mass>", "<mass>0.8</mas>", "in element <mass>",
                "malformed XML (XML_ERROR_MISMATCHED_ELEMENT)"},
        BadCase{"MalformedAttribute", "cables", "name=\"at com\"", "name=\"at com", "in element <cable_ideal>",
                "malformed XML"},
        // Bodies.
        BadCase{"UnknownJointType", "bodies", "type=\"UNIVERSAL_XY\"", "type=\"R_W\"",
                "bodies_system/links/link_rigid[13]/joint@type", "unknown joint type 'R_W'", 0, "", "",
                "S_QUATERNION, SPATIAL_QUATERNION"},
        BadCase{"QuaternionNeedsFourValues", "bodies", "type=\"UNIVERSAL_XY\"", "type=\"S_QUATERNION\"",
                "bodies_system/links/link_rigid[13]/joint@q_initial", "expected 4 numbers, got 2"},
        BadCase{"MissingElement", "bodies", "          <mass>0.8</mass>\n", "", "bodies_system/links/link_rigid[3]/physical",
                "missing element <mass>", -1},
        BadCase{"GarbageNumber", "bodies", "<mass>0.8</mass>", "<mass>0.8kg</mass>", "link_rigid[3]/physical/mass",
                "expected a number, got '0.8kg'"},
        BadCase{"NotANumber", "bodies", "<com_location>0 0.15 0</com_location>", "<com_location>0 nan 0</com_location>",
                "link_rigid[2]/physical/com_location", "entry 2: expected a finite number, got 'nan'"},
        BadCase{"InfiniteNumber", "bodies", "<com_location>0 0.15 0</com_location>",
                "<com_location>0 -inf 0</com_location>", "link_rigid[2]/physical/com_location",
                "expected a finite number, got '-inf'"},
        BadCase{"WrongCount", "bodies", "<end_location>0 0.3 0</end_location>", "<end_location>0 0.3</end_location>",
                "link_rigid[2]/physical/end_location", "expected 3 numbers, got 2 ('0 0.3')"},
        BadCase{"WrongCountInAttribute", "bodies", "q_initial=\"0.1\"", "q_initial=\"0.1 0.2\"",
                "link_rigid[2]/joint@q_initial", "expected 1 number, got 2"},
        BadCase{"NaNJointLimit", "bodies", "q_max=\"1.5\"", "q_max=\"NaN\"", "link_rigid[2]/joint@q_max",
                "expected a finite number, got 'NaN'"},
        BadCase{"JointLimitsInverted", "bodies", "q_min=\"-1.5\"", "q_min=\"2\"", "link_rigid[2]/joint@q_min",
                "is above q_max"},
        BadCase{"ActuatedNotBoolean", "bodies", "actuated=\"true\"", "actuated=\"yes\"", "link_rigid[4]/joint@actuated",
                "expected true or false"},
        BadCase{"MissingJointAttribute", "bodies", " q_initial=\"0.3\"", "", "link_rigid[4]/joint",
                "missing attribute 'q_initial'"},
        BadCase{"NegativeMass", "bodies", "<mass>0.8</mass>", "<mass>-0.8</mass>", "link_rigid[3]/physical/mass",
                "positive mass"},
        BadCase{"InertiaNotPositiveDefinite", "bodies", "<Ixx>0.01</Ixx>", "<Ixx>-0.01</Ixx>",
                "link_rigid[3]/physical/inertia", "positive semi-definite", -1},
        BadCase{"InertiaUnknownReference", "bodies", "<inertia ref=\"joint\">", "<inertia ref=\"origin\">",
                "link_rigid[11]/physical/inertia@ref", "expected 'com' or 'joint'"},
        BadCase{"UnknownChildElement", "bodies", "<end_location>0 0.3 0</end_location>", "<end_loc>0 0.3 0</end_loc>",
                "link_rigid[2]/physical/end_loc", "unknown element <end_loc> in <physical>"},
        BadCase{"UnsupportedLinkKind", "bodies", "      <link_rigid num=\"1\"",
                "      <link_flexible num=\"1\"/>\n      <link_rigid num=\"1\"", "bodies_system/links/link_flexible",
                "unknown element <link_flexible> in <links> (trispace reads <link_rigid>)"},
        BadCase{"LinkNumberOutOfOrder", "bodies", "<link_rigid num=\"3\"", "<link_rigid num=\"4\"", "link_rigid[3]@num",
                "this is link_rigid number 3"},
        BadCase{"ParentOutOfRange", "bodies", "<num>12</num>", "<num>14</num>", "link_rigid[13]/parent/num",
                "parent link 14 is out of range (0 = base, links are 1..13)"},
        BadCase{"ParentForwardReference", "bodies", "<num>1</num>", "<num>3</num>", "link_rigid[2]/parent/num",
                "is not defined before link 2"},
        BadCase{"ParentNotAnInteger", "bodies", "<num>1</num>", "<num>1.0</num>", "link_rigid[2]/parent/num",
                "expected an integer, got '1.0'"},
        // Cables.
        BadCase{"AttachmentLinkOutOfRange", "cables", "<link>11</link>", "<link>14</link>",
                "cables/cable_set[1]/cable_ideal[3]/attachments/attachment[2]/link", "link 14 is out of range"},
        BadCase{"AttachmentLinkNegative", "cables", "<link>0</link>", "<link>-1</link>",
                "cable_ideal[1]/attachments/attachment[1]/link", "link -1 is out of range"},
        BadCase{"NegativeMinimumForce", "cables", "<force_min>1</force_min>", "<force_min>-1</force_min>",
                "cable_ideal[1]/properties/force_min", "must be >= 0"},
        BadCase{"MinimumForceAboveMaximum", "cables", "<force_min>2.5</force_min>", "<force_min>60</force_min>",
                "cable_ideal[2]/properties/force_min", "is above force_max"},
        BadCase{"MissingForceMax", "cables", "        <force_max>100</force_max>\n", "", "cable_ideal[1]/properties",
                "missing element <force_max>", -2},
        BadCase{"CableWithOneAttachment", "cables",
                "        <attachment>\n          <link>1</link>\n          <location>-0.1 0.0 0.1</location>\n"
                "        </attachment>\n",
                "", "cable_ideal[1]/attachments", "at least two <attachment>s, got 1", -5},
        BadCase{"BadAttachmentReference", "cables", "attachment_reference=\"com\"", "attachment_reference=\"centre\"",
                "cable_ideal[3]@attachment_reference", "expected 'joint' or 'com'"},
        BadCase{"UnknownPulleyKindNamesTheReadableSets", "cables",
                "<base_rotating_pulley>\n          <fixed_location>0 0 2</fixed_location>\n"
                "          <pulley_radius>0.05</pulley_radius>\n          <cable_entry_vector>0 0 1</cable_entry_vector>\n"
                "        </base_rotating_pulley>",
                "<base_fixed_pulley>\n          <fixed_location>0 0 2</fixed_location>\n        </base_fixed_pulley>",
                "cables/cable_set[2]/cable_ideal/attachments/base_fixed_pulley", "<base_fixed_pulley> is not supported",
                0, "pulleys", "", "can read: main, single"},
        BadCase{"ScrewPulleyIsRefusedSayingWhy", "cables",
                "<base_rotating_pulley>\n          <fixed_location>0 0 2</fixed_location>\n"
                "          <pulley_radius>0.05</pulley_radius>\n          <cable_entry_vector>0 0 1</cable_entry_vector>\n"
                "        </base_rotating_pulley>",
                "<screw_base_rotating_pulley>\n          <constant_winch_point>0 0 2</constant_winch_point>\n"
                "          <winch_vector>1 0 0</winch_vector>\n          <cable_pulley_entry_vector>0 0 1</cable_pulley_entry_vector>\n"
                "          <pulley_radius>0.05</pulley_radius>\n          <winch_radius>0.06</winch_radius>\n"
                "          <winch_groove_width>0.002</winch_groove_width>\n        </screw_base_rotating_pulley>",
                "cables/cable_set[2]/cable_ideal/attachments/screw_base_rotating_pulley",
                "its cable outlet moves along winch_vector by winch_groove_width per drum turn", 0, "pulleys", "",
                "can read: main, single"},
        BadCase{"QInitialOutsideLimitsAsTheYamlReaderSays", "bodies", "q_initial=\"0.1\" q_min=\"-1.5\"",
                "q_initial=\"1.6\" q_min=\"-1.5\"", "link_rigid[2]/joint@q_initial",
                "q_initial[0] = 1.600000 lies outside [q_min, q_max] = [-1.500000, 1.500000] (CASPR loads it"},
        BadCase{"UnknownCablePropertyIsStillRefused", "cables", "<force_max>100</force_max>",
                "<force_max>100</force_max><stiffness>5</stiffness>", "cable_ideal[1]/properties/stiffness",
                "unknown element <stiffness> in <properties>"},
        BadCase{"PAxisZero", "bodies", "type=\"R_X\" q_initial=\"0.1\"", "type=\"P_AXIS\" axis=\"0 0 0\" q_initial=\"0.1\"",
                "link_rigid[2]/joint@axis", "the axis must not be zero"},
        BadCase{"PulleyNotFirst", "cables", "        <base_rotating_pulley>\n          <fixed_location>0 0 2</fixed_location>",
                "        <attachment><link>0</link><location>0 0 3</location></attachment>\n"
                "        <base_rotating_pulley>\n          <fixed_location>0 0 2</fixed_location>",
                "cables/cable_set[2]/cable_ideal/attachments/base_rotating_pulley",
                "must be the cable's first attachment", 1, "pulleys"},
        BadCase{"PulleyRadiusZero", "cables", "<pulley_radius>0.05</pulley_radius>", "<pulley_radius>0</pulley_radius>",
                "cables/cable_set[2]/cable_ideal/attachments/base_rotating_pulley/pulley_radius",
                "the pulley radius must be positive", 0, "pulleys"},
        BadCase{"SpringCableNamesTheReadableSets", "cables", "<cable_vsd_polynomial", "<cable_vsd_polynomial",
                "cables/cable_set[3]/cable_vsd_polynomial", "<cable_vsd_polynomial> is not supported", 0, "springs", "",
                "can read: main, pulleys, single"},
        BadCase{"UnknownCableSet", "cables", "<cables default", "<cables default", "cables",
                "no cable set 'nope' in the file; it has: main, pulleys, springs, single", 0, "nope"},
        BadCase{"UnknownDefaultCableSet", "cables", "default_cable_set=\"main\"", "default_cable_set=\"gone\"",
                "cables@default_cable_set", "no cable set 'gone'"},
        BadCase{"DuplicateCableSet", "cables", "<cable_set id=\"single\">", "<cable_set id=\"main\">",
                "cables/cable_set[4]@id", "duplicate cable set id 'main'"},
        BadCase{"AttachmentLocationWrongCount", "cables", "<location>-1.0 0.0 2.0</location>",
                "<location>-1.0 0.0</location>", "cable_ideal[1]/attachments/attachment[1]/location",
                "expected 3 numbers, got 2"},
        // Operational spaces.
        BadCase{"OperationalLinkOutOfRange", "operational_spaces", "<link>13</link>", "<link>0</link>",
                "operational_set[1]/pose_euler_xyz/link", "link 0 is out of range"},
        BadCase{"UnsupportedOperationalKind", "operational_spaces", "<position name=\"defaults\">\n      <link>2</link>\n    </position>",
                "<velocity name=\"v\">\n      <link>2</link>\n    </velocity>",
                "operational_set[3]/velocity", "operational space <velocity> is not supported", 0, "", "reduced_poses"},
        BadCase{"OrientationWithSomeAngles", "operational_spaces", "active_axes=\"abg\"", "active_axes=\"ab\"",
                "operational_set[1]/orientation_euler_xyz/axes@active_axes", "always all three XYZ Euler angles"},
        BadCase{"PoseWithSomeAngles", "operational_spaces", "active_axes=\"xyzabg\"", "active_axes=\"xyzag\"",
                "operational_set[1]/pose_euler_xyz/axes@active_axes", "always all three XYZ Euler angles"},
        BadCase{"AxesOutOfOrder", "operational_spaces", "active_axes=\"xz\"", "active_axes=\"zx\"",
                "operational_set[1]/position/axes@active_axes", "in that order"},
        BadCase{"AxesUnknownLetter", "operational_spaces", "active_axes=\"xz\"", "active_axes=\"xw\"",
                "operational_set[1]/position/axes@active_axes", "expected letters among 'xyz'"},
        BadCase{"AngleInPositionSpace", "operational_spaces", "active_axes=\"xz\"", "active_axes=\"xa\"",
                "operational_set[1]/position/axes@active_axes", "expected letters among 'xyz'"},
        BadCase{"UnknownOperationalSet", "operational_spaces", "<operational_spaces default", "<operational_spaces default",
                "operational_spaces", "no operational set 'nope' in the file; it has: all, pose_yz, reduced_poses", 0, "",
                "nope"},
        BadCase{"OffsetWrongCount", "operational_spaces", "<offset>0.1 0.0 0.0</offset>", "<offset>0.1 0.0</offset>",
                "operational_set[1]/position/offset", "expected 3 numbers, got 2"},
        // Trajectories.
        BadCase{"BadTimeDefinition", "trajectories", "time_definition=\"absolute\"", "time_definition=\"absolut\"",
                "operational_trajectories/quintic_spline_trajectory[1]@time_definition", "expected 'absolute' or 'relative'"},
        BadCase{"AbsoluteTimesNotIncreasing", "trajectories", "<point time=\"4\">", "<point time=\"1.0\">",
                "quintic_spline_trajectory[1]/points/point[3]@time", "times must increase"},
        BadCase{"RelativeDurationNotPositive", "trajectories", "<point time=\"0.5\">", "<point time=\"-0.5\">",
                "quintic_spline_trajectory[2]/points/point[3]@time", "must be positive"},
        BadCase{"FirstPointWithATime", "trajectories", "<point>\n          <y>0.1 0.2 0.3</y>",
                "<point time=\"2\">\n          <y>0.1 0.2 0.3</y>", "quintic_spline_trajectory[1]/points/point[1]@time",
                "its time must be 0 or absent"},
        BadCase{"MissingTime", "trajectories", "<point time=\"1.5\">", "<point>",
                "quintic_spline_trajectory[1]/points/point[2]", "missing attribute 'time'"},
        BadCase{"GarbageTime", "trajectories", "<point time=\"1.5\">", "<point time=\"1.5s\">",
                "quintic_spline_trajectory[1]/points/point[2]@time", "expected a number, got '1.5s'"},
        BadCase{"BadTimeStep", "trajectories", "time_step=\"0.005\"", "time_step=\"0\"",
                "quintic_spline_trajectory[1]@time_step", "time_step must be positive"},
        BadCase{"WaypointOfWrongDimension", "trajectories", "<y>0.2 0.3 0.4</y>", "<y>0.2 0.3</y>",
                "quintic_spline_trajectory[1]/points/point[2]/y", "expected 3 numbers (the operational dimension), got 2"},
        BadCase{"VelocityOfWrongDimension", "trajectories", "<y_dot>0.5 0 0</y_dot>", "<y_dot>0.5 0</y_dot>",
                "quintic_spline_trajectory[2]/points/point[2]/y_dot", "expected 3 numbers"},
        BadCase{"MissingWaypoint", "trajectories", "          <y>0.2 0.3 0.4</y>\n", "",
                "quintic_spline_trajectory[1]/points/point[2]", "missing element <y>", -1},
        BadCase{"TooFewPoints", "trajectories",
                "        <point time=\"2.0\">\n          <y>1 2 4</y>\n          <y_dot>0.5 0 0</y_dot>\n        </point>\n"
                "        <point time=\"0.5\">\n          <y>1 3 4</y>\n          <y_ddot>0 0 1</y_ddot>\n        </point>\n",
                "", "quintic_spline_trajectory[2]/points", "at least two <point>s, got 1", -4},
        BadCase{"UnknownTrajectoryKind", "trajectories", "<linear_spline_trajectory id=\"lines\"",
                "<spline_trajectory/>\n    <linear_spline_trajectory id=\"lines\"",
                "operational_trajectories/spline_trajectory", "unknown trajectory kind <spline_trajectory>"},
        BadCase{"DuplicateTrajectoryId", "trajectories", "id=\"relative_move\"", "id=\"absolute_move\"",
                "quintic_spline_trajectory[2]@id", "duplicate trajectory id 'absolute_move'"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(CasprErrors, MissingFilesNameThePath) {
  expectError([] { loadCasprModel("/nonexistent/robot_bodies.xml", fixture("cables"), ""); },
              {"/nonexistent/robot_bodies.xml", "cannot open file"});
  expectError([] { loadCasprModel(fixture("bodies"), "/nonexistent/robot_cables.xml", ""); },
              {"/nonexistent/robot_cables.xml", "cannot open file"});
  expectError([] { loadCasprOperationalTrajectories("/nonexistent/robot_trajectories.xml"); },
              {"/nonexistent/robot_trajectories.xml", "cannot open file"});
  expectError([] { loadCasprModel("/nonexistent/robot"); }, {"/nonexistent/robot", "no such CASPR model directory"});
  expectError([] { loadModel("/nonexistent/robot", "caspr"); }, {"/nonexistent/robot", "no such CASPR model directory"});
}

TEST(CasprErrors, WrongKindOfFile) {
  expectError([] { loadCasprModel(fixture("cables"), fixture("cables"), ""); },
              {fixture("cables") + ":4:", "the root element is <cables>, expected <bodies_system>"});
  const std::string dir = test::scratchDir("empty_file");
  test::writeFile(dir + "/x_bodies.xml", "");
  expectError([&] { loadCasprModel(dir + "/x_bodies.xml", fixture("cables"), ""); },
              {dir + "/x_bodies.xml", "malformed XML (XML_ERROR_EMPTY_DOCUMENT)"});
}

TEST(CasprErrors, DirectoryWithMissingOrAmbiguousFiles) {
  const std::string dir = test::scratchDir("ambiguous");
  test::writeFile(dir + "/a_bodies.xml", test::readFile(fixture("bodies")));
  expectError([&] { loadCasprModel(dir); }, {dir, "no *_cables.xml file in the directory"});
  test::writeFile(dir + "/b_cables.xml", test::readFile(fixture("cables")));
  test::writeFile(dir + "/c_cables.xml", test::readFile(fixture("cables")));
  expectError([&] { loadCasprModel(dir); }, {dir, "several *_cables.xml files (b_cables.xml, c_cables.xml)"});
  // The cables file with the bodies file's prefix wins.
  test::writeFile(dir + "/a_cables.xml", test::readFile(fixture("cables")));
  EXPECT_EQ(loadCasprModel(dir).m, 4);
  EXPECT_EQ(loadCasprModel(dir).r, 0);  // no operational spaces file
  test::writeFile(dir + "/z_bodies.xml", test::readFile(fixture("bodies")));
  expectError([&] { loadCasprModel(dir); }, {dir, "several *_bodies.xml files (a_bodies.xml, z_bodies.xml)"});
  // Naming the bodies file resolves it (with its own cables file).
  test::writeFile(dir + "/z_cables.xml", test::readFile(fixture("cables")));
  EXPECT_EQ(loadCasprModel(dir + "/z_bodies.xml").name, "z");
  const std::string empty = test::scratchDir("no_bodies");
  expectError([&] { loadCasprModel(empty); }, {empty, "no *_bodies.xml file"});
  expectError([&] { loadCasprModel(fixture("cables")); }, {"expected a CASPR model directory"});
}

TEST(CasprErrors, BadOptions) {
  CasprOptions options;
  options.defaultEffortBound = -1;
  expectError([&] { loadFixture(options); }, {"default effort bound", "positive"});
  CasprOptions opSet;
  opSet.opSet = "all";
  expectError([&] { loadCasprModel(fixture("bodies"), fixture("cables"), "", opSet); },
              {"operational set 'all' was asked for but no operational spaces file was given"});
}

// Cut each file anywhere: a ModelError (or, rarely, a file that still parses), never a crash or
// another exception.
TEST(CasprErrors, TruncatedFilesNeverCrash) {
  const std::string dir = test::scratchDir("truncated");
  for (const char* kind : {"bodies", "cables", "operational_spaces", "trajectories"}) {
    const std::string text = test::readFile(fixture(kind));
    for (size_t cut = 0; cut + 2 < text.size(); cut += 97) {
      for (const char* k : {"bodies", "cables", "operational_spaces", "trajectories"})
        test::writeFile(dir + "/allkinds_" + k + ".xml", std::string(k) == kind ? text.substr(0, cut) : test::readFile(fixture(k)));
      try {
        if (std::string(kind) == "trajectories") loadCasprOperationalTrajectories(dir + "/allkinds_trajectories.xml");
        else loadCasprModel(dir);
        ADD_FAILURE() << kind << " cut at " << cut << " loaded";
      } catch (const ModelError& e) {
        EXPECT_NE(std::string(e.what()).find(dir + "/allkinds_" + kind + ".xml"), std::string::npos) << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace trispace
