#pragma once
// The readers of an experiment file's sections, one file each (experiment_trajectory.cpp,
// experiment_controller.cpp, experiment_plant.cpp for plant and sensing, experiment_robot.cpp for
// robot and online, experiment_learning.cpp), and the small readers they share
// (experiment_io.cpp). Private to the library.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "trispace/io/experiment_io.hpp"
#include "trispace/trajectory/fourier.hpp"
#include "yaml_node.hpp"

namespace trispace::io {

// A path inside a file, taken relative to the file's directory unless absolute.
std::string resolvePath(const std::string& base, const std::string& path);
// A count such as an iteration limit: an integer of at least 1 (0 would make every run fail or
// every solve stop at once).
int readCount(const YamlNode& node);
// A noise seed: an integer >= 0 (a negative one would wrap round to a huge unsigned number).
std::uint64_t readSeed(const YamlNode& node);

// A joint_fourier trajectory section's series (its keys checked), for model's n joints.
std::unique_ptr<JointFourier> readJointFourierSeries(const YamlNode& node, const Model& model);
std::shared_ptr<const Trajectory> readTrajectory(const YamlNode& node, const std::string& baseDir, const Model& model);
void readController(const YamlNode& node, const Model& model, Experiment& ex);
void readPlant(const YamlNode& node, Experiment& ex);
void readSensing(const YamlNode& node, Experiment& ex);
// loadModel reads robot.model's file (resolved and in the format the experiment's model was read).
void readRobot(const YamlNode& node, Experiment& ex, const std::function<Model(const std::string&)>& loadModel);
void readOnline(const YamlNode& node, const Model& model, Experiment& ex);
void readLearning(const YamlNode& node, const Model& model, Experiment& ex);

}  // namespace trispace::io
