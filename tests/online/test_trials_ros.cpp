// A shortened Section IX session online through ROS against the virtual robot (ros_trials.sh
// starts roscore on a free loopback port and cleans up). Skipped without ROS.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "support/files_and_cli.hpp"

TEST(TrialsRos, ShortSectionNineSessionThroughTheVirtualRobot) {
  const std::string out = trispace::test::scratchDir("trials_ros");
  const std::string cmd = "bash " + trispace::paths::sourceDir() + "/tests/online/ros_trials.sh " +
                          trispace::paths::cli() + " " + trispace::paths::sourceDir() + " " + out + " > " + out +
                          "/script.log 2>&1";
  const int status = std::system(cmd.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 77) GTEST_SKIP() << "no ROS (roscore or a ROS-enabled trispace)";
  ASSERT_EQ(code, 0) << trispace::test::readFile(out + "/script.log");
  const std::string learn = trispace::test::readFile(out + "/session/learn.json");
  EXPECT_NE(learn.find("\"evaluations\": 3"), std::string::npos) << learn;
  std::ifstream csv(out + "/session/trials.csv");
  std::string line;
  int rows = 0, ok = 0;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    ++rows;
    std::stringstream s(line);
    std::string trial, iteration, success;
    std::getline(s, trial, ',');
    std::getline(s, iteration, ',');
    std::getline(s, success, ',');
    ok += success == "1";
  }
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(ok, 3);
}
