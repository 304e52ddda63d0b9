// An experiment can name a CASPR model directory and choose its cable set (model_options).
#include <gtest/gtest.h>

#include "trispace/io/experiment_io.hpp"

namespace trispace {
namespace {

std::string experimentText(const std::string& options) {
  const std::string x = "[0.59362933635842, 0.7339822003926162, 0, 0, 0, 0.5, 0.5, 1.84, 0, 0, 0]";
  return "model: " + std::string(TRISPACE_TEST_DIR) + "/fixtures/caspr/allkinds\n" + options +
         "trajectory:\n  type: spline\n  times: [0, 1]\n  points: [" + x + ", " + x + "]\n";
}

TEST(ExperimentWithCasprModel, UsesTheDefaultOrTheChosenCableSet) {
  const Experiment byDefault = parseExperiment(experimentText(""), "exp.yaml", ".");
  EXPECT_EQ(byDefault.model->m, 4);
  const Experiment single = parseExperiment(experimentText("model_options: {cable_set: single}\n"), "exp.yaml", ".");
  EXPECT_EQ(single.model->m, 1);
  EXPECT_EQ(single.model->n, byDefault.model->n);
}

TEST(ExperimentWithCasprModel, AnUnknownCableSetNamesTheExperimentLine) {
  try {
    parseExperiment(experimentText("model_options: {cable_set: nothere}\n"), "exp.yaml", ".");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exp.yaml:1:"), std::string::npos) << what;
    EXPECT_NE(what.find("nothere"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace trispace
