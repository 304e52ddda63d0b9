#pragma once
// The calibration area's tests run an experiment on the simulated robot (run --robot sim, as
// fast as possible) and read its log.csv back: one helper for both test files.
#include <string>

#include "support/files_and_cli.hpp"
#include "trispace/io/log_writer.hpp"
#include "trispace/online/online_runner.hpp"
#include "trispace/robots/sim/sim_robot.hpp"

namespace trispace::test {

// Runs the experiment at theta0 and writes the log to scratchDir(folder)/log.csv (a folder per
// case: ctest runs the cases as separate processes at once, and scratchDir empties its folder).
inline std::string runLogged(const Experiment& ex, const std::string& folder) {
  const std::string path = scratchDir(folder) + "/log.csv";
  SimulatedRobot robot(*ex.model, ex.plant, ex.sensing, ex.robot);
  robot.reset(ex.run.q0, VecX::Zero(ex.model->n), ex.seed);
  OnlineSettings s;
  s.realtime = false;
  s.simulation = &robot;
  CsvLogWriter log(path, ex, true);
  OnlineRunner runner(ex, robot, s);
  runner.run(ex.theta0, &log);
  return path;
}

}  // namespace trispace::test
