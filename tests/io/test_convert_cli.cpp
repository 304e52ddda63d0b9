// `trispace convert caspr` and `trispace inspect` on a CASPR directory, run as a user would.
#include <gtest/gtest.h>

#include <random>

#include "io_test_util.hpp"
#include "trispace/io/caspr.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace {
namespace {

std::string fixture(const std::string& kind) { return test::casprFixtureDir() + "/allkinds_" + kind + ".xml"; }

void expectSameModel(const Model& a, const Model& b) {
  std::mt19937 rng(5);
  test::expectSameTerms(a, b, rng, 3);
}

TEST(ConvertCaspr, DirectoryToYamlFile) {
  const std::string scratch = test::scratchDir("convert_dir");
  const std::string out = scratch + "/robot.yaml";
  const test::CliResult r = test::runCli({"convert", "caspr", test::casprFixtureDir(), "-o", out}, scratch);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const std::string text = test::readFile(out);
  // The file says where it came from and that the effort bounds are a default.
  EXPECT_NE(text.find("# Converted by 'trispace convert caspr' from:"), std::string::npos);
  EXPECT_NE(text.find("allkinds_bodies.xml"), std::string::npos);
  EXPECT_NE(text.find("every actuated joint got +-100"), std::string::npos);
  expectSameModel(loadModelYaml(out), loadCasprModel(test::casprFixtureDir()));
}

TEST(ConvertCaspr, ExplicitFilesAndSetsToStandardOutput) {
  const std::string scratch = test::scratchDir("convert_files");
  const test::CliResult r =
      test::runCli({"convert", "caspr", "--bodies", fixture("bodies"), "--cables", fixture("cables"), "--opspace",
                    fixture("operational_spaces"), "--cable-set", "single", "--opspace-set", "pose_yz",
                    "--effort-bound", "12.5", "--name", "converted"},
                   scratch);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Model model = parseModelYaml(r.out, "stdout.yaml");
  EXPECT_EQ(model.name, "converted");
  EXPECT_EQ(model.m, 1);
  EXPECT_EQ(model.r, 5);
  EXPECT_EQ(model.tauMax, VecX::Constant(4, 12.5));
  CasprOptions options;
  options.cableSet = "single";
  options.opSet = "pose_yz";
  options.defaultEffortBound = 12.5;
  expectSameModel(model, loadCasprModel(fixture("bodies"), fixture("cables"), fixture("operational_spaces"), options));
}

TEST(ConvertCaspr, ErrorsNameFileLineAndElementAndExitWithTwo) {
  const std::string scratch = test::scratchDir("convert_errors");
  test::CliResult r =
      test::runCli({"convert", "caspr", test::casprFixtureDir(), "--cable-set", "springs"}, scratch);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("allkinds_cables.xml:95: cables/cable_set[3]/cable_vsd_polynomial"), std::string::npos) << r.err;
  r = test::runCli({"convert", "caspr", test::casprFixtureDir(), "--bodies", fixture("bodies")}, scratch);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("either a model directory or --bodies"), std::string::npos) << r.err;
  r = test::runCli({"convert", "caspr", "--bodies", fixture("bodies")}, scratch);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("both --bodies and --cables"), std::string::npos) << r.err;
  r = test::runCli({"convert", "caspr", "--bodies", "/nonexistent_bodies.xml", "--cables", fixture("cables")}, scratch);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("/nonexistent_bodies.xml: cannot open file"), std::string::npos) << r.err;
  r = test::runCli({"convert", "caspr", test::casprFixtureDir(), "-o", "/nonexistent/dir/x.yaml"}, scratch);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("cannot write file"), std::string::npos) << r.err;
}

TEST(InspectCaspr, AcceptsADirectoryByDetectionOrFormat) {
  const std::string scratch = test::scratchDir("inspect_dir");
  const test::CliResult detected = test::runCli({"inspect", test::casprFixtureDir(), "--json"}, scratch);
  ASSERT_EQ(detected.exitCode, 0) << detected.err;
  const test::CliResult named =
      test::runCli({"inspect", test::casprFixtureDir(), "--model-format", "caspr", "--json"}, scratch);
  ASSERT_EQ(named.exitCode, 0) << named.err;
  EXPECT_EQ(detected.out, named.out);
  const std::string yaml = scratch + "/robot.yaml";
  ASSERT_EQ(test::runCli({"convert", "caspr", test::casprFixtureDir(), "-o", yaml}, scratch).exitCode, 0);
  EXPECT_EQ(test::runCli({"inspect", yaml, "--json"}, scratch).out, detected.out);
}

}  // namespace
}  // namespace trispace
