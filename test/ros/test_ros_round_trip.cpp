// The same experiment in one process and split into `texplore ros-serve` +
// `texplore ros-agent` over ROS (a rosmaster of the test's own): identical
// episode returns in deterministic mode on Two Room and Mountain Car, and
// the car served in real time at 10 Hz and learned with RTMBA, its missed
// ticks and act latency over the ROS hop reported by both sides.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "ros_test_support.hpp"

namespace {

using namespace rostest;

const std::string kExperiments = std::string(TEXPLORE_SOURCE_DIR) + "/experiments/ros/";

std::vector<double> numbers(const std::vector<std::string>& v) {
  std::vector<double> out;
  for (const auto& s : v) out.push_back(std::strtod(s.c_str(), nullptr));
  return out;
}

// Runs FILE in process, then served and learned over ROS; returns of all three.
struct Split {
  std::vector<double> in_process, agent, served;
  std::string serve_output, agent_output;
};

Split run_split(const std::string& name, const std::string& file, const std::string& episodes) {
  TempDir dir(name);
  Split s;
  {
    Process run(texplore({"run", file, "--output", (dir.path / "in-process").string(), "--quiet", "--episodes",
                          episodes}),
                dir.path / "run.log");
    EXPECT_EQ(run.wait(120), 0) << run.output();
    s.in_process = numbers(returns_of(dir.path / "in-process" / "episodes.csv"));
  }
  Master master(dir.path);
  EXPECT_TRUE(master.up());
  ServeAndLearn run(file, dir.path, episodes);
  Process &serve = run.serve, &agent = run.agent;
  EXPECT_EQ(agent.wait(120), 0) << agent.output() << "\n--- ros-serve:\n" << serve.output();
  EXPECT_EQ(serve.wait(30), 0) << serve.output();
  s.agent = numbers(returns_of(dir.path / "agent" / "episodes.csv"));
  s.served = numbers(returns_of(dir.path / "served" / "episodes.csv"));
  s.serve_output = serve.output();
  s.agent_output = agent.output();
  return s;
}

TEST(RosRoundTrip, TwoRoomsSplitOverRosEqualsInProcess) {
  const Split s = run_split("two-rooms", kExperiments + "two_rooms.yaml", "3");
  ASSERT_EQ(s.in_process.size(), 3u);
  EXPECT_EQ(s.agent, s.in_process) << s.agent_output;
  EXPECT_EQ(s.served, s.in_process) << s.serve_output;
  EXPECT_TRUE(contains(s.serve_output, "integer_states: true")) << s.serve_output;
}

TEST(RosRoundTrip, MountainCarSplitOverRosEqualsInProcess) {
  const Split s = run_split("mountain-car", kExperiments + "mountain_car.yaml", "2");
  ASSERT_EQ(s.in_process.size(), 2u);
  EXPECT_EQ(s.agent, s.in_process) << s.agent_output;
  EXPECT_EQ(s.served, s.in_process) << s.serve_output;
}

// A column of a CSV by name, as numbers.
std::vector<double> column(const fs::path& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) head.push_back(c);
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::string c;
    for (size_t i = 0; std::getline(r, c, ','); ++i)
      if (i < head.size() && head[i] == name) out.push_back(std::strtod(c.c_str(), nullptr));
  }
  return out;
}

TEST(RosRoundTrip, VehicleInRealTimeAt10HzWithRtmba) {
  TempDir dir("vehicle");
  Master master(dir.path);
  const std::string file = kExperiments + "vehicle_velocity.yaml";
  // Two episodes of 30 ticks: 6 s of driving.
  const fs::path yaml = dir.path / "vehicle.yaml";
  std::string text = read_file(file);
  text.replace(text.find("realtime_period_ms: 100}"), 24, "realtime_period_ms: 100, max_steps: 30}");
  text.replace(text.find("max_steps: 100"), 14, "max_steps: 30");
  write_file(yaml, text);
  ServeAndLearn run(yaml.string(), dir.path, "2");
  Process &serve = run.serve, &agent = run.agent;
  ASSERT_EQ(agent.wait(60), 0) << agent.output() << "\n--- ros-serve:\n" << serve.output();
  ASSERT_EQ(serve.wait(30), 0) << serve.output();
  EXPECT_TRUE(contains(serve.output(), "real time on the env's own clock")) << serve.output();
  const fs::path served = dir.path / "served" / "episodes.csv", learned = dir.path / "agent" / "episodes.csv";
  // The robot side ran two whole episodes of 30 ticks; the agent acted on
  // each tick it saw (a tick it missed shows in deadline_misses).
  EXPECT_EQ(column(served, "steps"), (std::vector<double>{30, 30})) << read_file(served);
  const std::vector<double> steps = column(learned, "steps"), missed = column(learned, "deadline_misses");
  ASSERT_EQ(steps.size(), 2u) << read_file(learned);
  for (size_t i = 0; i < steps.size(); ++i) {
    EXPECT_GE(steps[i], 1);
    EXPECT_LE(steps[i], 30);
  }
  // The robot side counts its ticks and those it had to hold the last action
  // for; it measures the act latency over the ROS hop (state-reward out to
  // action in). The agent reports its missed ticks (deadline_misses) and its
  // own act latency. Values depend on the machine's load: only their
  // presence and sanity are checked.
  for (double t : column(served, "ticks")) EXPECT_GE(t, 30);
  for (double h : column(served, "held_ticks")) EXPECT_LE(h, 30);
  for (double l : column(served, "act_latency_median_us")) EXPECT_GT(l, 0);
  for (double l : column(served, "act_latency_max_us")) EXPECT_GT(l, 0);
  EXPECT_EQ(missed.size(), 2u) << read_file(learned);
  EXPECT_TRUE(contains(read_file(dir.path / "served" / "summary.json"), "\"held_ticks\""));
}

}  // namespace
