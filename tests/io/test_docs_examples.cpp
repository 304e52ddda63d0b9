// The annotated examples of docs/model-format.md and docs/experiment-format.md load and run, so
// the documentation cannot drift from the readers.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "trispace/io/experiment_io.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace {
namespace {

// The first ```yaml block after the heading that starts with `heading`.
std::string exampleAfter(const std::string& doc, const std::string& heading) {
  std::ifstream in(std::string(TRISPACE_SOURCE_DIR) + "/docs/" + doc);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const size_t h = s.find(heading);
  EXPECT_NE(h, std::string::npos) << doc << " has no heading " << heading;
  const size_t a = s.find("```yaml\n", h);
  const size_t b = s.find("```", a + 8);
  EXPECT_NE(a, std::string::npos);
  return s.substr(a + 8, b - a - 8);
}

TEST(DocsExamples, ModelFormatExampleLoads) {
  const Model model = parseModelYaml(exampleAfter("model-format.md", "## An annotated complete example"), "example.yaml");
  EXPECT_GT(model.n, 0);
  EXPECT_GT(model.m, model.n - model.p);
}

TEST(DocsExamples, ExperimentFormatExampleRuns) {
  const Experiment ex = parseExperiment(exampleAfter("experiment-format.md", "## An annotated example"), "example.yaml",
                                        std::string(TRISPACE_SOURCE_DIR) + "/docs");
  Simulation sim = ex.makeSimulation();
  const RunResult r = sim.run(ex.theta0, ex.seed, false);
  EXPECT_TRUE(r.success) << r.failureReason;
}

}  // namespace
}  // namespace trispace
