// ros_env facing a bad or failing environment node: a fake node in this
// process (roscpp, the rl_msgs headers) publishes what a broken robot
// would, and `texplore run` learns on it through ros_env. Each fault ends
// with a one-line error naming the topic and the publisher, and what was
// finished is kept.
#include <gtest/gtest.h>

#include <ros/ros.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

#include "rl_msgs/RLAction.h"
#include "rl_msgs/RLEnvDescription.h"
#include "rl_msgs/RLExperimentInfo.h"
#include "rl_msgs/RLStateReward.h"
#include "ros_test_support.hpp"

namespace {

using namespace rostest;

// One master and one ROS node for this process (roscpp starts once).
class FakeEnvTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("env-faults");
    master_ = new Master(dir_->path);
    int argc = 0;
    ros::init(argc, nullptr, "fake_env", ros::init_options::NoSigintHandler);
    node_ = new ros::NodeHandle();
    spinner_ = new ros::AsyncSpinner(1);
    spinner_->start();
  }
  static void TearDownTestSuite() {
    spinner_->stop();
    ros::shutdown();
    delete master_;
    delete dir_;
  }
  static TempDir* dir_;
  static Master* master_;
  static ros::NodeHandle* node_;
  static ros::AsyncSpinner* spinner_;
};
TempDir* FakeEnvTest::dir_ = nullptr;
Master* FakeEnvTest::master_ = nullptr;
ros::NodeHandle* FakeEnvTest::node_ = nullptr;
ros::AsyncSpinner* FakeEnvTest::spinner_ = nullptr;

rl_msgs::RLStateReward state(std::vector<float> s, float reward = 0, bool terminal = false) {
  rl_msgs::RLStateReward m;
  m.state = std::move(s);
  m.reward = reward;
  m.terminal = terminal;
  return m;
}

// A chain of `length` steps per episode: the state is the step number,
// reward -1, terminal at the end, and the next episode starts at once (as
// the book's robots do). `answer` may replace the state-reward of an action
// (by its count from 1) or suppress it (return false).
class FakeEnv {
 public:
  using Answer = std::function<bool(int count, rl_msgs::RLStateReward& reply)>;

  FakeEnv(ros::NodeHandle& nh, rl_msgs::RLEnvDescription description, rl_msgs::RLStateReward start, int length,
          Answer answer)
      : start_(std::move(start)), length_(length), answer_(std::move(answer)) {
    description_pub_ = nh.advertise<rl_msgs::RLEnvDescription>("rl_env/rl_env_description", 1, true);
    description_pub_.publish(description);
    // Every agent that subscribes gets the start state at once (the
    // configuration check's ros_env too, which ignores it).
    ros::AdvertiseOptions o = ros::AdvertiseOptions::create<rl_msgs::RLStateReward>(
        "rl_env/rl_state_reward", 1000,
        [this](const ros::SingleSubscriberPublisher& p) {
          std::lock_guard<std::mutex> lock(m_);
          step_ = 0;
          p.publish(start_);
        },
        ros::SubscriberStatusCallback(), ros::VoidConstPtr(), nullptr);
    state_pub_ = nh.advertise(o);
    const boost::function<void(const rl_msgs::RLAction::ConstPtr&)> on_action =
        [this](const rl_msgs::RLAction::ConstPtr&) { act(); };
    action_sub_ = nh.subscribe("rl_agent/rl_action", 1000, on_action);
  }
  int actions() const { return count_.load(); }

 private:
  void act() {
    std::lock_guard<std::mutex> lock(m_);
    const int count = ++count_;
    ++step_;
    const bool end = step_ >= length_;
    rl_msgs::RLStateReward reply = state({static_cast<float>(step_), 0}, -1, end);
    if (!answer_(count, reply)) return;
    state_pub_.publish(reply);
    if (end) {
      step_ = 0;
      state_pub_.publish(start_);
    }
  }

  std::mutex m_;
  rl_msgs::RLStateReward start_;
  int length_;
  Answer answer_;
  int step_ = 0;
  std::atomic<int> count_{0};
  ros::Publisher description_pub_, state_pub_;
  ros::Subscriber action_sub_;
};

rl_msgs::RLEnvDescription chain_description() {
  rl_msgs::RLEnvDescription d;
  d.num_actions = 2;
  d.num_states = 2;
  d.min_state_range = {0, 0};
  d.max_state_range = {10, 1};
  d.max_reward = 0;
  d.reward_range = 1;
  d.episodic = true;
  d.title = "chain";
  return d;
}

// An agent on ros_env with a short timeout: 4 episodes, tabular R-MAX.
std::string agent_yaml(const fs::path& out) {
  return "name: faults\n"
         "env: {name: ros_env, params: {timeout: 1, connect_timeout: 2, integer_states: true}}\n"
         "agent:\n"
         "  model: {name: tabular_model}\n"
         "  planner: {name: value_iteration}\n"
         "architecture: {type: sequential, deterministic: true}\n"
         "experiment: {trials: 1, episodes: 4, seed: 3, output: " +
         out.string() + "}\n";
}

struct RunResult {
  int status;
  std::string output;
};

RunResult run_agent(const fs::path& dir) {
  write_file(dir / "agent.yaml", agent_yaml(dir / "out"));
  Process p(texplore({"run", (dir / "agent.yaml").string(), "--quiet"}), dir / "agent.log");
  const int status = p.wait(60);
  return {status, p.output()};
}

TEST_F(FakeEnvTest, LearnsOnAWellBehavedNode) {
  FakeEnv env(*node_, chain_description(), state({0, 0}), 5, [](int, rl_msgs::RLStateReward&) { return true; });
  TempDir dir("env-ok");
  const RunResult r = run_agent(dir.path);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(returns_of(dir.path / "out" / "episodes.csv"), (std::vector<std::string>{"-5", "-5", "-5", "-5"}));
  EXPECT_EQ(env.actions(), 20);
}

TEST_F(FakeEnvTest, DescriptionWhoseRangesDisagreeWithNumStatesIsRefused) {
  rl_msgs::RLEnvDescription d = chain_description();
  d.min_state_range = {0, 0, 0};
  FakeEnv env(*node_, d, state({0, 0}), 5, [](int, rl_msgs::RLStateReward&) { return true; });
  TempDir dir("env-ranges");
  const RunResult r = run_agent(dir.path);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "ros_env: /rl_env/rl_env_description from /fake_env: min_state_range has 3 values "
                                 "and max_state_range 2, but num_states is 2"))
      << r.output;
}

TEST_F(FakeEnvTest, StateOfTheWrongLengthFailsTheTrialKeepingFinishedEpisodes) {
  FakeEnv env(*node_, chain_description(), state({0, 0}), 5, [](int count, rl_msgs::RLStateReward& reply) {
    if (count == 8) reply.state.push_back(1);  // episode 2, step 3
    return true;
  });
  TempDir dir("env-length");
  const RunResult r = run_agent(dir.path);
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "ros_env: /rl_env/rl_state_reward from /fake_env: state has 3 values, but the "
                                 "description (/rl_env/rl_env_description) has num_states 2"))
      << r.output;
  EXPECT_EQ(returns_of(dir.path / "out" / "episodes.csv"), (std::vector<std::string>{"-5"}));
}

TEST_F(FakeEnvTest, NanInAStateOrARewardFailsTheTrial) {
  {
    FakeEnv env(*node_, chain_description(), state({0, std::numeric_limits<float>::quiet_NaN()}), 5,
                [](int, rl_msgs::RLStateReward&) { return true; });
    TempDir dir("env-nan-state");
    const RunResult r = run_agent(dir.path);
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_TRUE(contains(r.output, "ros_env: /rl_env/rl_state_reward from /fake_env: state[1] is nan")) << r.output;
  }
  {
    FakeEnv env(*node_, chain_description(), state({0, 0}), 5, [](int count, rl_msgs::RLStateReward& reply) {
      if (count == 2) reply.reward = std::numeric_limits<float>::quiet_NaN();
      return true;
    });
    TempDir dir("env-nan-reward");
    const RunResult r = run_agent(dir.path);
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_TRUE(contains(r.output, "ros_env: /rl_env/rl_state_reward from /fake_env: reward is nan")) << r.output;
  }
}

TEST_F(FakeEnvTest, EnvironmentThatStopsPublishingTimesOutKeepingFinishedEpisodes) {
  FakeEnv env(*node_, chain_description(), state({0, 0}), 5, [](int count, rl_msgs::RLStateReward&) {
    return count <= 12;  // silent from episode 3, step 3 on
  });
  TempDir dir("env-silent");
  const RunResult r = run_agent(dir.path);
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "ros_env: no state-reward on /rl_env/rl_state_reward for 1 s (timeout) after "
                                 "action"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "at step 3 of episode 3: the environment node stopped publishing")) << r.output;
  EXPECT_EQ(returns_of(dir.path / "out" / "episodes.csv"), (std::vector<std::string>{"-5", "-5"}));
}

TEST_F(FakeEnvTest, NoEnvironmentNodeIsReportedAfterConnectTimeout) {
  TempDir dir("env-none");
  const RunResult r = run_agent(dir.path);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "ros_env: no environment description on /rl_env/rl_env_description within 2 s "
                                 "(connect_timeout)"))
      << r.output;
}

// The other direction: a bad agent (this process's node) sends
// `texplore ros-serve` an action its env does not have.
TEST_F(FakeEnvTest, ActionOutOfRangeStopsRosServeWithTheCause) {
  TempDir dir("serve-bad-action");
  Process serve(texplore({"ros-serve", std::string(TEXPLORE_SOURCE_DIR) + "/experiments/ros/two_rooms.yaml",
                          "--output", (dir.path / "served").string()}),
                dir.path / "serve.log");
  std::atomic<int> states{0};
  const boost::function<void(const rl_msgs::RLStateReward::ConstPtr&)> on_state =
      [&](const rl_msgs::RLStateReward::ConstPtr&) { ++states; };
  ros::Subscriber sub = node_->subscribe("rl_env/rl_state_reward", 10, on_state);
  ros::Publisher actions = node_->advertise<rl_msgs::RLAction>("rl_agent/rl_action", 10);
  ASSERT_TRUE(eventually([&] { return states.load() > 0; }, 20)) << serve.output();
  rl_msgs::RLAction a;
  a.action = 7;
  actions.publish(a);
  EXPECT_EQ(serve.wait(20), 1) << serve.output();
  EXPECT_TRUE(contains(serve.output(), "texplore: error: ros-serve: /rl_agent/rl_action: action 7 is out of range: "
                                       "env 'two_rooms' has 4 actions (0..3)"))
      << serve.output();
  EXPECT_TRUE(contains(read_file(dir.path / "served" / "summary.json"), "\"stopped_by\": \"error\""));
}

// An observer (as `rostopic echo`) that subscribes to the state-rewards and
// leaves again is not the agent: the agent's trial goes on.
TEST_F(FakeEnvTest, AnObserverComingAndGoingDoesNotEndTheTrial) {
  TempDir dir("serve-observer");
  const std::string file = std::string(TEXPLORE_SOURCE_DIR) + "/experiments/ros/two_rooms.yaml";
  ServeAndLearn run(file, dir.path, "3");
  Process &serve = run.serve, &agent = run.agent;
  ASSERT_TRUE(eventually([&] { return contains(serve.output(), "trial 1: agent connected"); }, 30)) << serve.output();
  {
    std::atomic<int> seen{0};
    const boost::function<void(const rl_msgs::RLStateReward::ConstPtr&)> on_state =
        [&](const rl_msgs::RLStateReward::ConstPtr&) { ++seen; };
    ros::Subscriber observer = node_->subscribe("rl_env/rl_state_reward", 10, on_state);
    EXPECT_TRUE(eventually([&] { return seen.load() >= 3; }, 20));
  }  // the observer leaves mid-episode
  EXPECT_EQ(agent.wait(60), 0) << agent.output() << "\n--- ros-serve:\n" << serve.output();
  EXPECT_EQ(serve.wait(30), 0) << serve.output();
  EXPECT_EQ(returns_of(dir.path / "served" / "episodes.csv").size(), 3u);
}

}  // namespace
