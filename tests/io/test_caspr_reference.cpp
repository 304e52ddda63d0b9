// The CASPR reference models (BMArm, SpiderBot_UR3, FASTKIT_Planar), imported as they are, give the
// same `trispace inspect --json` output as our hand-written models/*.yaml at random states. The
// reference files are not in the repository: they are looked for in $TRISPACE_CASPR_MODELS, then
// in <repo>/../shared/reference-models/caspr; when absent these tests are skipped and say so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "io_test_util.hpp"
#include "support/random_models.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/caspr.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace {
namespace {

std::string referenceDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("TRISPACE_CASPR_MODELS"); env && *env) return env;
  return (fs::path(TRISPACE_SOURCE_DIR).parent_path() / "shared" / "reference-models" / "caspr").string();
}

#define REQUIRE_REFERENCE_MODELS()                                                                      \
  const std::string refDir = referenceDir();                                                           \
  if (!std::filesystem::is_directory(refDir))                                                          \
  GTEST_SKIP() << "CASPR reference models not found at " << refDir                                      \
               << " (set TRISPACE_CASPR_MODELS to the folder holding BMArm/, SpiderBot_UR3/, ...); "   \
                  "skipping the comparison with models/*.yaml"

std::string join(const VecX& v) {
  std::string s;
  char buf[40];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    s += (i ? "," : "") + std::string(buf);
  }
  return s;
}

nlohmann::json inspect(const std::string& model, const VecX& q, const VecX& qdot, const std::string& scratch) {
  const test::CliResult r = test::runCli({"inspect", model, "--q=" + join(q), "--qdot=" + join(qdot), "--json"}, scratch);
  EXPECT_EQ(r.exitCode, 0) << "inspect " << model << ": " << r.err;
  return r.exitCode == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

// Every number of `a` equals the one in `b` to 1e-12 relative to the key's largest magnitude;
// returns the largest relative difference seen.
double compareKey(const std::string& key, const nlohmann::json& a, const nlohmann::json& b, double scale) {
  if (a.is_array()) {
    EXPECT_TRUE(b.is_array()) << key;
    EXPECT_EQ(a.size(), b.size()) << key;
    double worst = 0.0;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, compareKey(key, a[i], b[i], scale));
    return worst;
  }
  EXPECT_TRUE(a.is_number() && b.is_number()) << key << ": " << a << " vs " << b;
  if (!a.is_number() || !b.is_number()) return INFINITY;
  const double d = std::fabs(a.get<double>() - b.get<double>()) / scale;
  EXPECT_LE(d, 1e-12) << key << ": " << a << " vs " << b;
  return d;
}

double largest(const nlohmann::json& j) {
  if (j.is_array()) {
    double m = 0.0;
    for (const auto& e : j) m = std::max(m, largest(e));
    return m;
  }
  return j.is_number() ? std::fabs(j.get<double>()) : 0.0;
}

// Compares `trispace inspect --json` of our YAML and of `other` at `states` random states; returns
// the largest relative difference.
double compareInspect(const std::string& yamlName, const std::string& other, int states, const std::string& scratch) {
  const Model model = loadModelYaml(test::shippedModelPath(yamlName));
  std::mt19937 rng(2024);
  double worst = 0.0;
  for (int s = 0; s < states; ++s) {
    const VecX q = test::randomState(rng, model), qdot = test::randomVector(rng, model.n, 1.0);
    const nlohmann::json a = inspect(test::shippedModelPath(yamlName), q, qdot, scratch);
    const nlohmann::json b = inspect(other, q, qdot, scratch);
    if (a.is_null() || b.is_null()) return INFINITY;
    EXPECT_EQ(a.size(), b.size());
    for (const auto& [key, value] : a.items()) {
      EXPECT_TRUE(b.contains(key)) << key;
      if (b.contains(key)) worst = std::max(worst, compareKey(key, value, b[key], std::max(1.0, largest(value))));
    }
  }
  return worst;
}

struct Reference {
  const char* yaml;
  const char* dir;
  const char* cableSet;  // "" = the file's default
};

const Reference kReferences[] = {
    {"bmarm", "BMArm", ""},  // default set WORKING
    {"spiderarm", "SpiderBot_UR3", "CUcablerobotWfoutPulley"},  // the default set has pulleys
    {"fastkit_planar", "FASTKIT_Planar", ""},
};

constexpr int kStates = 12;

TEST(CasprReference, ImportedModelsInspectLikeOurYaml) {
  REQUIRE_REFERENCE_MODELS();
  for (const Reference& ref : kReferences) {
    const std::string scratch = test::scratchDir(std::string("ref_") + ref.dir);
    const std::string dir = refDir + "/" + ref.dir;
    double worst = 0.0;
    // The directory as it is (when its default cable set is the one our YAML uses).
    if (std::string(ref.cableSet).empty()) worst = std::max(worst, compareInspect(ref.yaml, dir, kStates, scratch));
    // Through `trispace convert caspr` and our YAML reader.
    const std::string converted = scratch + "/converted.yaml";
    std::vector<std::string> args = {"convert", "caspr", dir, "-o", converted};
    if (*ref.cableSet) args.insert(args.end(), {"--cable-set", ref.cableSet});
    const test::CliResult r = test::runCli(args, scratch);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    worst = std::max(worst, compareInspect(ref.yaml, converted, kStates, scratch));
    std::cout << "[ compare  ] " << ref.dir << " vs models/" << ref.yaml << ".yaml: largest relative difference "
              << worst << " over " << kStates << " random states\n";
    RecordProperty(std::string(ref.dir) + "_max_relative_difference", std::to_string(worst));
  }
}

TEST(CasprReference, ImportedModelsHaveThePapersDimensions) {
  REQUIRE_REFERENCE_MODELS();
  for (const Reference& ref : kReferences) {
    CasprOptions options;
    options.cableSet = ref.cableSet;
    const Model caspr = loadCasprModel(refDir + "/" + ref.dir, options);
    const Model ours = loadModelYaml(test::shippedModelPath(ref.yaml));
    EXPECT_EQ(caspr.n, ours.n) << ref.dir;
    EXPECT_EQ(caspr.m, ours.m) << ref.dir;
    EXPECT_EQ(caspr.p, ours.p) << ref.dir;
    EXPECT_EQ(caspr.r, ours.r) << ref.dir;
    EXPECT_EQ(caspr.qMin, ours.qMin) << ref.dir;
    EXPECT_EQ(caspr.qMax, ours.qMax) << ref.dir;
    EXPECT_EQ(caspr.qInitial, ours.qInitial) << ref.dir;
    EXPECT_EQ(caspr.fMin, ours.fMin) << ref.dir;
    EXPECT_EQ(caspr.fMax, ours.fMax) << ref.dir;
    EXPECT_EQ(caspr.activeDofs, ours.activeDofs) << ref.dir;
  }
}

// SpiderBot_UR3's default cable set leaves the base over pulleys whose entry points are (nearly)
// the point set's base points: each cable is within a few pulley radii of the point set's length,
// and pulls the platform in nearly the same direction.
TEST(CasprReference, SpiderBotPulleySetImports) {
  REQUIRE_REFERENCE_MODELS();
  const Model pulleys = loadCasprModel(refDir + "/SpiderBot_UR3");
  CasprOptions options;
  options.cableSet = "CUcablerobotWfoutPulley";
  const Model points = loadCasprModel(refDir + "/SpiderBot_UR3", options);
  ASSERT_EQ(pulleys.m, points.m);
  for (const Cable& cable : pulleys.cables) EXPECT_TRUE(cable.hasPulley) << cable.name;
  Data a(pulleys), b(points);
  updateCableKinematics(pulleys, a, pulleys.qInitial);
  updateCableKinematics(points, b, points.qInitial);
  for (int c = 0; c < pulleys.m; ++c) {
    EXPECT_LT(std::fabs(a.l[c] - b.l[c]), 4 * pulleys.cables[c].pulley.radius) << pulleys.cables[c].name;
    // The tangent leaves the pulley towards the platform: nearly the straight cable's direction.
    EXPECT_GT(a.L.row(c).normalized().dot(b.L.row(c).normalized()), 0.95) << pulleys.cables[c].name;
  }
}

// Every model of the CASPR library that is here (including ones this test has never seen) imports
// with its default sets, or, when its default cable set is not ideal, with the ideal set the error
// names; its terms at the initial state are finite. Only a model with no ideal cable set (such as
// SpiderBot_UR3_Test's screw pulleys) or one that starts outside its joint limits (SJTUSnake) may
// fail, and it must say so.
TEST(CasprReference, WholeLibraryImportsAndIsInspected) {
  REQUIRE_REFERENCE_MODELS();
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(refDir))
    if (entry.is_directory()) dirs.push_back(entry.path());
  std::sort(dirs.begin(), dirs.end());
  int imported = 0, refused = 0;
  for (const fs::path& dir : dirs) {
    bool hasBodies = false;
    for (const auto& f : fs::directory_iterator(dir)) hasBodies |= f.path().string().size() > 11 &&
        f.path().string().compare(f.path().string().size() - 11, 11, "_bodies.xml") == 0;
    if (!hasBodies) continue;  // templates/
    const std::string name = dir.filename().string();
    CasprOptions options;
    std::string how = "default sets";
    Model model;
    try {
      try {
        model = loadCasprModel(dir.string(), options);
      } catch (const ModelError& e) {
        // A non-ideal default cable set names the sets that can be read: take the first.
        const std::string what = e.what();
        const std::string marker = "that trispace can read: ";
        const size_t at = what.find(marker);
        if (at == std::string::npos) throw;
        const size_t from = at + marker.size();
        options.cableSet = what.substr(from, what.find_first_of(", (", from) - from);
        how = "cable set " + options.cableSet;
        model = loadCasprModel(dir.string(), options);
      }
    } catch (const ModelError& e) {
      const std::string what = e.what();
      const bool noIdealSet = what.find("No cable set in this file is made of ideal cables") != std::string::npos;
      const bool startsOutside = what.find("lies outside [q_min, q_max]") != std::string::npos;
      EXPECT_TRUE(noIdealSet || startsOutside)
          << name << ": refused for another reason than non-ideal cables or a start outside the limits: " << what;
      std::cout << "[ library  ] " << name << ": refused: " << what << "\n";
      ++refused;
      continue;
    }
    Data data(model);
    updateModel(model, data, model.qInitial, VecX::Zero(model.n));
    EXPECT_TRUE(data.l.allFinite() && data.L.allFinite() && data.M.allFinite() && data.G.allFinite()) << name;
    EXPECT_TRUE((data.l.array() > 0.0).all()) << name;
    const std::string singular = singularMassMatrixReport(model, model.qInitial);
    std::cout << "[ library  ] " << name << " (" << how << "): n = " << model.n << ", m = " << model.m
              << ", p = " << model.p << ", r = " << model.r << (singular.empty() ? "" : "; warning: " + singular) << "\n";
    ++imported;
  }
  std::cout << "[ library  ] " << imported << " imported, " << refused << " refused\n";
  EXPECT_GT(imported, 0);
}

// 2_DoF_VSD's default cable set is made of springs: a located error that names the ideal set.
TEST(CasprReference, NonIdealDefaultSetNamesTheIdealSet) {
  REQUIRE_REFERENCE_MODELS();
  try {
    loadCasprModel(refDir + "/2_DoF_VSD");
    ADD_FAILURE() << "2_DoF_VSD's spring cables loaded";
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2_DoF_VSD_cables.xml:5: cables/cable_set[1]/cable_vsd_torsion_spring[1]"), std::string::npos) << what;
    EXPECT_NE(what.find("Cable sets in this file that trispace can read: stiff"), std::string::npos) << what;
  }
  CasprOptions options;
  options.cableSet = "stiff";
  EXPECT_EQ(loadCasprModel(refDir + "/2_DoF_VSD", options).m, 4);
}

// SpiderBot_UR3_Test's cables leave the base over screw pulleys, whose outlet moves as the cable
// winds from a start the XML does not give: refused, at the first one, saying why.
TEST(CasprReference, ScrewPulleysAreRefusedSayingWhy) {
  REQUIRE_REFERENCE_MODELS();
  try {
    loadCasprModel(refDir + "/SpiderBot_UR3_Test");
    ADD_FAILURE() << "SpiderBot_UR3_Test's screw pulleys loaded";
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("SpiderBot_UR3_Test_cables.xml:12: cables/cable_set[1]/cable_ideal[1]/attachments/"
                        "screw_base_rotating_pulley: <screw_base_rotating_pulley> is not supported: its cable outlet "
                        "moves along winch_vector"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("from a starting position the XML does not give"), std::string::npos) << what;
  }
}

// SJTUSnake starts at 0.6 rad outside its +-0.35 limits: CASPR loads it; convert and inspect both
// refuse it, with the same located message (docs/model-format.md, *Joints*).
TEST(CasprReference, StartOutsideTheLimitsIsRefusedByConvertAndInspect) {
  REQUIRE_REFERENCE_MODELS();
  const std::string scratch = test::scratchDir("ref_sjtu");
  const std::string expected = "SJTUSnake_bodies.xml:6: bodies_system/links/link_rigid[1]/joint@q_initial: "
                               "q_initial[0] = 0.600000 lies outside [q_min, q_max] = [-0.350000, 0.350000]";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"convert", "caspr", refDir + "/SJTUSnake", "-o", scratch + "/out.yaml"},
        std::vector<std::string>{"inspect", refDir + "/SJTUSnake"}}) {
    const test::CliResult r = test::runCli(args, scratch);
    EXPECT_EQ(r.exitCode, 2) << args[0];
    EXPECT_NE(r.err.find(expected), std::string::npos) << args[0] << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(scratch + "/out.yaml"));
}

TEST(CasprReference, ExampleModels) {
  REQUIRE_REFERENCE_MODELS();
  const Model twoS = loadCasprModel(refDir + "/Example_2S");  // com-referenced attachments
  EXPECT_EQ(twoS.n, 6);
  EXPECT_EQ(twoS.m, 8);
  EXPECT_EQ(twoS.r, 3);
  const Model spatial = loadCasprModel(refDir + "/Example_spatial");  // default_operational_set=""
  EXPECT_EQ(spatial.n, 6);
  EXPECT_EQ(spatial.m, 7);
  EXPECT_EQ(spatial.r, 0);
  // A thin rod with a zero moment of inertia about its own axis, which its R_Y joints never turn
  // it about: a semi-definite inertia with a positive definite M.
  const Model rod = loadCasprModel(refDir + "/Example_2R_planar_XZ");
  EXPECT_EQ(rod.n, 2);
  EXPECT_EQ(singularMassMatrixReport(rod, rod.qInitial), "");
  // CAREX's arm hangs straight down at q_initial with no moment about its own axis: it imports,
  // and what needs M says which direction has no inertia.
  const Model carex = loadCasprModel(refDir + "/CAREX");
  EXPECT_NE(singularMassMatrixReport(carex, carex.qInitial).find("link 'upper_arm' q3 (S_EULER_XYZ rotation about z)"),
            std::string::npos);
}

TEST(CasprReference, OperationalTrajectoriesLoad) {
  REQUIRE_REFERENCE_MODELS();
  struct Expect {
    const char* dir;
    int dim;
    size_t count;
  };
  for (const Expect& e : {Expect{"BMArm", 3, 5}, Expect{"SpiderBot_UR3", 6, 4}, Expect{"FASTKIT_Planar", 3, 3},
                          Expect{"Example_2R_planar_XZ", -1, 1}, Expect{"Example_2S", -1, 1},
                          Expect{"Example_spatial", -1, 0}}) {
    const std::string file = refDir + "/" + e.dir + "/" + e.dir + "_trajectories.xml";
    const auto trajs = loadCasprOperationalTrajectories(file, e.dim);
    EXPECT_EQ(trajs.size(), e.count) << e.dir;
    for (const auto& t : trajs) {
      EXPECT_EQ(t.times.front(), 0.0);
      EXPECT_EQ(t.times.size(), static_cast<size_t>(t.y.rows()));
      for (size_t i = 1; i < t.times.size(); ++i) EXPECT_GT(t.times[i], t.times[i - 1]) << e.dir << " " << t.id;
    }
  }
  // FASTKIT_Planar's "star" is relative: five 2.5 s segments.
  const CasprTrajectory star =
      loadCasprOperationalTrajectory(refDir + "/FASTKIT_Planar/FASTKIT_Planar_trajectories.xml", "star", 3);
  EXPECT_EQ(star.times, (std::vector<double>{0.0, 2.5, 5.0, 7.5, 10.0, 12.5}));
  EXPECT_EQ(star.y.row(1), Eigen::RowVector3d(-0.92, -1.77, 1.5));
  EXPECT_EQ(star.timeStep, 0.005);
}

}  // namespace
}  // namespace trispace
