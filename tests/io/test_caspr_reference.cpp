// The CASPR reference models (BMArm, SpiderBot_UR3, FASTKIT_Planar), imported as they are, give the
// same `trispace inspect --json` output as our hand-written models/*.yaml at random states. The
// reference files are not in the repository: they are looked for in $TRISPACE_CASPR_MODELS, then
// in <repo>/../shared/reference-models/caspr; when absent these tests are skipped and say so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "io_test_util.hpp"
#include "support/random_models.hpp"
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

TEST(CasprReference, SpiderBotDefaultCableSetNamesThePointAttachmentSet) {
  REQUIRE_REFERENCE_MODELS();
  const std::string scratch = test::scratchDir("ref_spider_default");
  const test::CliResult r = test::runCli({"inspect", refDir + "/SpiderBot_UR3", "--model-format", "caspr"}, scratch);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("SpiderBot_UR3_cables.xml:12:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("base_rotating_pulley> is not supported"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("can read: CUcablerobotWfoutPulley"), std::string::npos) << r.err;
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
  // A thin rod with a zero moment of inertia: not a model trispace can use; the message says where.
  try {
    loadCasprModel(refDir + "/Example_2R_planar_XZ");
    ADD_FAILURE() << "Example_2R_planar_XZ loaded";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("Example_2R_planar_XZ_bodies.xml:12: "
                                         "bodies_system/links/link_rigid[1]/physical/inertia"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("positive definite"), std::string::npos) << e.what();
  }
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
