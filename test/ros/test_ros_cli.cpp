// The command lines of `texplore ros-serve` and `texplore ros-agent`: help,
// usage errors and bad input, each a one-line message and its exit status.
#include <gtest/gtest.h>

#include <string>

#include "ros_test_support.hpp"

namespace {

using namespace rostest;

struct Ran {
  int status;
  std::string output;
};

Ran run(const std::vector<std::string>& args, const std::string& name) {
  TempDir dir(name);
  Process p(texplore(args), dir.path / "out.log");
  const int status = p.wait(60);
  return {status, p.output()};
}

const std::string kTwoRooms = std::string(TEXPLORE_SOURCE_DIR) + "/experiments/ros/two_rooms.yaml";

TEST(RosCli, BothCommandsHaveHelp) {
  const Ran serve = run({"ros-serve", "--help"}, "help-serve");
  EXPECT_EQ(serve.status, 0);
  EXPECT_TRUE(contains(serve.output, "usage: texplore ros-serve FILE.yaml")) << serve.output;
  const Ran agent = run({"help", "ros-agent"}, "help-agent");
  EXPECT_EQ(agent.status, 0);
  EXPECT_TRUE(contains(agent.output, "usage: texplore ros-agent FILE.yaml")) << agent.output;
  const Ran main = run({"--help"}, "help-main");
  EXPECT_TRUE(contains(main.output, "ros-serve FILE.yaml")) << main.output;
}

TEST(RosCli, UsageAndInputErrorsAreOneLine) {
  const Ran jobs = run({"ros-agent", kTwoRooms, "--jobs", "2"}, "cli-jobs");
  EXPECT_EQ(jobs.status, 2);
  EXPECT_TRUE(contains(jobs.output, "texplore ros-agent: --jobs: ros-agent runs one trial at a time")) << jobs.output;
  // Nothing listens on port 1: no master.
  ::setenv("ROS_MASTER_URI", "http://127.0.0.1:1", 1);
  const Ran no_master = run({"ros-serve", kTwoRooms}, "cli-master");
  EXPECT_EQ(no_master.status, 1);
  EXPECT_TRUE(contains(no_master.output, "texplore: error: ros-serve: no ROS master answers at http://127.0.0.1:1 "
                                         "(ROS_MASTER_URI)"))
      << no_master.output;
  TempDir dir("cli-serve-ros-env");
  write_file(dir.path / "remote.yaml",
             "env: ros_env\nagent: {model: tabular_model, planner: value_iteration}\n");
  const Ran remote = run({"ros-serve", (dir.path / "remote.yaml").string()}, "cli-remote");
  EXPECT_EQ(remote.status, 1);
  EXPECT_TRUE(contains(remote.output, "remote.yaml:1:6: env: ros_env is the agent's side of the interface"))
      << remote.output;
}

}  // namespace
