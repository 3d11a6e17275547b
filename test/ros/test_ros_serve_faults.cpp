// `texplore ros-serve` and `texplore ros-agent` against each other when
// things go away: the master mid-episode (the episode goes on over the
// connections the nodes have; a new agent cannot connect), Ctrl-C, and ROS
// shutting a node down (another node of the same name).
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <string>

#include "ros_test_support.hpp"

namespace {

using namespace rostest;

const std::string kTwoRooms = std::string(TEXPLORE_SOURCE_DIR) + "/experiments/ros/two_rooms.yaml";

TEST(RosServeFaults, MasterGoingAwayMidEpisodeLosesNothing) {
  TempDir dir("master-away");
  Master master(dir.path);
  ServeAndLearn run(kTwoRooms, dir.path, "3");
  Process &serve = run.serve, &agent = run.agent;
  // Episode 1 (over 200 steps) is under way when the master goes.
  ASSERT_TRUE(eventually([&] { return contains(serve.output(), "trial 1: agent connected"); }, 30)) << serve.output();
  master.stop();
  ASSERT_FALSE(master.up());
  EXPECT_EQ(agent.wait(60), 0) << agent.output();
  EXPECT_EQ(serve.wait(30), 0) << serve.output();
  EXPECT_EQ(returns_of(dir.path / "agent" / "episodes.csv").size(), 3u);
  EXPECT_EQ(returns_of(dir.path / "served" / "episodes.csv"), returns_of(dir.path / "agent" / "episodes.csv"));
  // Without a master, a new node cannot find its peers: said at once.
  Process late(texplore({"ros-agent", kTwoRooms, "--output", (dir.path / "late").string(), "--quiet"}),
               dir.path / "late.log");
  EXPECT_EQ(late.wait(60), 1) << late.output();
  EXPECT_TRUE(contains(late.output(), "ros_env: no ROS master answers at " + master.uri())) << late.output();
}

TEST(RosServeFaults, CtrlCStopsRosServeAndKeepsItsLog) {
  TempDir dir("serve-ctrl-c");
  Master master(dir.path);
  Process serve(texplore({"ros-serve", kTwoRooms, "--output", (dir.path / "served").string()}), dir.path / "serve.log");
  ASSERT_TRUE(eventually([&] { return contains(serve.output(), "waiting for an agent"); }, 20)) << serve.output();
  serve.signal(SIGINT);
  EXPECT_EQ(serve.wait(20), 130) << serve.output();
  EXPECT_TRUE(contains(serve.output(), "(interrupted)")) << serve.output();
  EXPECT_TRUE(contains(read_file(dir.path / "served" / "summary.json"), "\"interrupted\": true"));
}

TEST(RosServeFaults, CtrlCStopsRosAgentResumably) {
  TempDir dir("agent-ctrl-c");
  Master master(dir.path);
  ServeAndLearn run(kTwoRooms, dir.path, "1000");
  Process &serve = run.serve, &agent = run.agent;
  ASSERT_TRUE(eventually([&] { return contains(serve.output(), "trial 1: agent connected"); }, 30)) << serve.output();
  agent.signal(SIGINT);
  EXPECT_EQ(agent.wait(30), 130) << agent.output();
  EXPECT_TRUE(contains(agent.output(), "continue with: texplore run --resume")) << agent.output();
  // The agent left: ros-serve waits for the next one until Ctrl-C.
  serve.signal(SIGINT);
  EXPECT_EQ(serve.wait(20), 130) << serve.output();
}

TEST(RosServeFaults, RosShuttingTheNodeDownStopsRosServeCleanly) {
  TempDir dir("serve-replaced");
  Master master(dir.path);
  Process first(texplore({"ros-serve", kTwoRooms, "--output", (dir.path / "first").string()}), dir.path / "first.log");
  ASSERT_TRUE(eventually([&] { return contains(first.output(), "waiting for an agent"); }, 20)) << first.output();
  // A node of the same name makes the master shut the first one down.
  Process second(texplore({"ros-serve", kTwoRooms, "--output", (dir.path / "second").string()}),
                 dir.path / "second.log");
  EXPECT_EQ(first.wait(20), 130) << first.output();
  EXPECT_TRUE(contains(first.output(), "(ROS shut down)")) << first.output();
  EXPECT_TRUE(contains(read_file(dir.path / "first" / "summary.json"), "\"stopped_by\": \"ROS shut down\""));
  second.signal(SIGINT);
  EXPECT_EQ(second.wait(20), 130) << second.output();
}

TEST(RosServeFaults, RosShuttingTheAgentDownEndsItsTrialKeepingFinishedEpisodes) {
  TempDir dir("agent-replaced");
  Master master(dir.path);
  ServeAndLearn run(kTwoRooms, dir.path, "1000");
  Process &serve = run.serve, &agent = run.agent;
  ASSERT_TRUE(eventually([&] { return returns_of(dir.path / "served" / "episodes.csv").size() >= 2; }, 60))
      << serve.output();
  // Another agent node of the same name (on topics of its own) makes the
  // master shut the first one down.
  const fs::path other = dir.path / "other.yaml";
  write_file(other,
             "env: {name: ros_env, params: {namespace: elsewhere, connect_timeout: 1}}\n"
             "agent: {model: tabular_model, planner: value_iteration}\n");
  Process intruder(texplore({"ros-agent", other.string(), "--output", (dir.path / "other").string(), "--quiet"}),
                   dir.path / "other.log");
  EXPECT_EQ(agent.wait(30), 3) << agent.output();
  EXPECT_TRUE(contains(agent.output(), "ros_env: ROS shut down")) << agent.output();
  EXPECT_GE(returns_of(dir.path / "agent" / "episodes.csv").size(), 2u) << agent.output();
  intruder.wait(30);
  // The file's one trial is over for ros-serve when its agent left.
  EXPECT_EQ(serve.wait(20), 0) << serve.output();
  EXPECT_EQ(returns_of(dir.path / "served" / "episodes.csv"), returns_of(dir.path / "agent" / "episodes.csv"));
}

}  // namespace
