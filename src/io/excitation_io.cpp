#include "trispace/io/excitation_io.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiment_sections.hpp"
#include "trispace/base/errors.hpp"
#include "trispace/io/experiment_io.hpp"

namespace trispace {

namespace {

YAML::Node flowList(const Eigen::Ref<const Eigen::VectorXd>& v) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (Eigen::Index i = 0; i < v.size(); ++i) node.push_back(v[i]);
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

YAML::Node rows(const Eigen::MatrixXd& m) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (Eigen::Index r = 0; r < m.rows(); ++r) node.push_back(flowList(m.row(r).transpose()));
  return node;
}

}  // namespace

void writeExcitationExperiment(const std::string& experimentPath, const FourierCoefficients& c, int periods,
                               const std::string& outputPath, const std::string& header) {
  namespace fs = std::filesystem;
  YAML::Node root;
  try {
    root = YAML::LoadFile(experimentPath);
  } catch (const YAML::Exception& e) {
    throw ConfigError(experimentPath + ": cannot read the experiment: " + e.what());
  }
  if (root["model"] && root["model"].IsScalar()) {
    const fs::path model(root["model"].as<std::string>());
    if (model.is_relative()) {
      const fs::path from = fs::absolute(fs::path(experimentPath)).parent_path() / model;
      const fs::path outDir = fs::absolute(fs::path(outputPath)).parent_path();
      root["model"] = fs::relative(fs::weakly_canonical(from), fs::weakly_canonical(outDir)).generic_string();
    }
  }
  const std::string name = root["name"] && root["name"].IsScalar() ? root["name"].as<std::string>() : std::string("experiment");
  root["name"] = name + "_excitation";
  root["description"] = "the experiment " + name + " with an excitation trajectory for dynamic identification (trispace excite)";
  Eigen::VectorXd q(c.q0.size()), qd(c.q0.size()), qdd(c.q0.size());
  JointFourier(c, periods).evaluate(0.0, q, qd, qdd);
  YAML::Node initial(YAML::NodeType::Map);
  initial["q"] = flowList(q);
  root["initial_state"] = initial;
  YAML::Node traj(YAML::NodeType::Map);
  traj["type"] = "joint_fourier";
  traj["period"] = c.period;
  traj["periods"] = periods;
  traj["q0"] = flowList(c.q0);
  traj["a"] = rows(c.a);
  traj["b"] = rows(c.b);
  root["trajectory"] = traj;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  std::ofstream file(outputPath);
  if (!file) throw ConfigError(outputPath + ": cannot write the experiment");
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) file << "# " << line << "\n";
  file << out.c_str() << "\n";
  if (!file) throw ConfigError(outputPath + ": cannot write the experiment");
}

JointFourier loadJointFourier(const std::string& experimentPath) {
  const Experiment ex = loadExperiment(experimentPath);
  const io::YamlNode root = io::YamlNode::loadFile(experimentPath, io::ErrorKind::Config);
  const io::YamlNode traj = root["trajectory"];
  if (traj["type"].asString() != "joint_fourier") traj["type"].fail("expected a joint_fourier trajectory");
  return *io::readJointFourierSeries(traj, *ex.model);
}

}  // namespace trispace
