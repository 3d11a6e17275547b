// A remote environment reached over ROS 1 with the book's five rl_msgs
// topics (docs/ros.md): the agent side of the interface. The spec comes from
// the latched description, seed experiences from rl_env/rl_seed, every
// observation from rl_env/rl_state_reward; actions go out on
// rl_agent/rl_action and each episode's figures on rl_agent/rl_experiment_info.
//
// Messages are handled on the caller's thread only: the object's callback
// queue is pumped while it waits, so no state is shared with ROS's threads.
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "rl_msgs/RLAction.h"
#include "rl_msgs/RLEnvDescription.h"
#include "rl_msgs/RLEnvSeedExperience.h"
#include "rl_msgs/RLExperimentInfo.h"
#include "rl_msgs/RLStateReward.h"
#include "texplore/sdk.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// One ROS node per process, started by the first ros_env and kept until the
// process ends: roscpp can be initialised once only, and a node that shut
// down cannot start again. The node never installs a SIGINT handler: Ctrl-C
// belongs to the host, which stops the run between steps.
void start_node(const std::string& node_name, double connect_timeout) {
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  if (!ros::isInitialized()) {
    int argc = 0;
    ros::init(argc, nullptr, node_name, ros::init_options::NoSigintHandler);
  }
  // Without a timeout, roscpp retries an absent master forever.
  ros::master::setRetryTimeout(ros::WallDuration(std::max(0.1, connect_timeout)));
  if (!ros::master::check())
    throw tx::StateError("ros_env: no ROS master answers at " + ros::master::getURI() +
                         " (ROS_MASTER_URI); start one (rosmaster --core, or roscore) and the environment node first");
  static ros::NodeHandle* keep_node_started = nullptr;
  if (!keep_node_started) {
    keep_node_started = new ros::NodeHandle();  // never destroyed: see above
    std::atexit([] { ros::shutdown(); });
  }
}

// Trials run at once in one process would share the topics, and each would
// see the other's observations.
std::atomic<int> g_live{0};

class RosEnv final : public tx::Env {
 public:
  explicit RosEnv(const tx::Context& ctx)
      : timeout_(ctx.params().get_real("timeout")),
        connect_timeout_(ctx.params().get_real("connect_timeout")),
        integer_states_(ctx.params().get_bool("integer_states")),
        max_steps_(ctx.params().get<uint32_t>("max_steps")) {
    const tx::Params& p = ctx.params();
    if (g_live.fetch_add(1) > 0) {
      g_live.fetch_sub(1);
      throw tx::StateError(
          "ros_env: another ros_env is already connected in this process; trials run at once would share the "
          "topics: run one trial at a time (--jobs 1, as 'texplore ros-agent' does)");
    }
    try {
      start_node(p.get_string("node_name"), connect_timeout_);
      connect(p.get_string("namespace"));
      spec_ = spec_from_description(p.get_real("discount"), p.get_real("action_rate_hz"), p.get_bool("realtime"));
    } catch (...) {
      g_live.fetch_sub(1);
      throw;
    }
  }

  RosEnv(const RosEnv&) = delete;
  std::unique_ptr<tx::Env> clone() const override {
    throw tx::Unsupported("ros_env: a remote environment cannot be copied");
  }

  ~RosEnv() override {
    // The remote side ends the episode it is in when the agent says so.
    if (steps_ > 0 && !reported_) {
      report_episode();
      ros::WallDuration(0.1).sleep();  // let the message leave before the publisher goes
    }
    g_live.fetch_sub(1);
  }

  static tx::Info info() {
    return {
        "ros_env", "1.0.0",
        "A remote environment reached over ROS 1 with the book's RL interface (Sec. 3.4, "
        "docs/ros.md): the rl_msgs messages RLEnvDescription (rl_env/rl_env_description, "
        "latched), RLEnvSeedExperience (rl_env/rl_seed), RLStateReward (rl_env/rl_state_reward), "
        "RLAction (rl_agent/rl_action) and RLExperimentInfo (rl_agent/rl_experiment_info), under "
        "`namespace`. The spec is built from the description: num_states features named "
        "state0.. with its ranges, num_actions actions named action0.., rewards in [max_reward - "
        "reward_range, max_reward], `episodic` from it; what the interface does not carry "
        "(discount, integer features, step cap, natural rate) comes from the parameters. Seed "
        "experiences are those that arrive before the first state-reward. reset takes the next "
        "state-reward (the remote side starts episodes: the seed is not used), step publishes "
        "the action and waits for the answering state-reward; at each episode's end (terminal, "
        "the agent's cap or the trial's end) the agent's RLExperimentInfo goes out. Real time "
        "(RTMBA): realtime_submit publishes the action, which the remote side holds until the "
        "next; each state-reward is one tick, a slow agent sees the newest and counts the ones "
        "it missed, and the action applied is the last one sent before it. Observations arrive "
        "as float32 (the interface's type). A description that does not match num_states, a "
        "state of the wrong length or a NaN is refused with the topic and the publisher; no "
        "state-reward within `timeout` ends the trial with an error (the episodes finished are "
        "kept). No copies; one ros_env per process at a time.",
        {tx::param::real("timeout", "10",
                         "Seconds to wait for a state-reward (after an action, at an episode's start, "
                         "or between ticks in real time) before giving up with an error.")
             .range(0.01, 86400),
         tx::param::real("connect_timeout", "30",
                         "Seconds to wait for the ROS master, the description and the first "
                         "state-reward when the object is created.")
             .range(0.1, 86400),
         tx::param::string("namespace", "",
                           "ROS namespace of the five topics (\"\" = the node's; e.g. car1 for "
                           "/car1/rl_env/rl_state_reward)."),
         tx::param::string("node_name", "texplore_agent",
                           "Name of the process's ROS node (the first ros_env in a process names it)."),
         tx::param::real("discount", "0.95", "The task's discount (not part of the description).")
             .range(0.0001, 1),
         tx::param::boolean("integer_states", "false",
                            "The state features are whole numbers (a grid world); their ranges must "
                            "then be whole too."),
         tx::param::uint32("max_steps", "0",
                           "The remote episode's step cap (the description has none): the episode is "
                           "truncated here after that many steps. 0 = none."),
         tx::param::real("action_rate_hz", "0",
                         "The remote side's control rate, reported in the spec (0 = untimed; RTMBA "
                         "then takes architecture.action_rate_hz).")
             .range(0, 1e6),
         tx::param::boolean("realtime", "true",
                            "Offer the real-time mode, so RTMBA acts on every state-reward the remote "
                            "side sends on its own clock; false = RTMBA paces itself and steps.")}};
  }

  tx::EnvSpec spec() const override { return spec_; }

  std::vector<tx::Experience> seed_experiences() override {
    await_first_state();
    return seeds_;
  }

  void reset(uint64_t /*seed*/, double* observation) override {
    await_first_state();
    if (steps_ > 0 && !reported_) {
      report_episode();
      // The remote side does not know yet that the episode ended (the
      // agent's cap): what is queued is of the old episode.
      states_.clear();
    }
    steps_ = 0;
    episode_return_ = 0;
    reported_ = false;
    const rl_msgs::RLStateReward msg = next_state("at the start of episode " + std::to_string(episodes_ + 1));
    write(msg, observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    send(action);
    const rl_msgs::RLStateReward msg = next_state("after action " + std::to_string(action) + " at step " +
                                                  std::to_string(steps_ + 1) + " of episode " +
                                                  std::to_string(episodes_ + 1));
    return count(msg, observation);
  }

  void realtime_start() override { last_heard_ = Clock::now(); }

  void realtime_submit(uint32_t action) override { send(action); }

  bool realtime_wait(uint64_t timeout_ns, uint64_t& tick, double* observation, tx::StepResult& result,
                     uint32_t& applied_action) override {
    const double wait = std::min(static_cast<double>(timeout_ns) * 1e-9, 86400.0);
    pump_until([&] { return !states_.empty(); }, wait);
    if (states_.empty()) {
      const double silent = std::chrono::duration<double>(Clock::now() - last_heard_).count();
      if (silent >= timeout_) throw silence("in real time at step " + std::to_string(steps_ + 1) + " of episode " +
                                            std::to_string(episodes_ + 1));
      return false;
    }
    // The newest tick wins; a terminal one is never skipped. The ticks
    // skipped are steps of the remote episode all the same (its step cap
    // counts them) and their rewards are in the return it is told.
    uint64_t consumed = 0;
    rl_msgs::RLStateReward msg;
    while (!states_.empty()) {
      msg = take_state();
      ++consumed;
      if (msg.terminal) break;
      if (!states_.empty()) {
        if (std::isfinite(msg.reward)) episode_return_ += msg.reward;
        ++steps_;
      }
    }
    ticks_ += consumed;
    tick = ticks_;
    applied_action = last_action_;
    result = count(msg, observation);
    return true;
  }

 private:
  // ---- connection -----------------------------------------------------------

  void connect(const std::string& ns) {
    nh_ = std::make_unique<ros::NodeHandle>(ns);
    nh_->setCallbackQueue(&queue_);
    topic_description_ = nh_->resolveName("rl_env/rl_env_description");
    topic_seed_ = nh_->resolveName("rl_env/rl_seed");
    topic_state_ = nh_->resolveName("rl_env/rl_state_reward");
    // Queues long enough that nothing the remote side sends between two
    // pumps is dropped (a seed burst, ticks while the agent is busy).
    const boost::function<void(const ros::MessageEvent<const rl_msgs::RLEnvDescription>&)> on_description =
        [this](const ros::MessageEvent<const rl_msgs::RLEnvDescription>& e) {
          description_ = *e.getMessage();
          description_from_ = e.getPublisherName();
          have_description_ = true;
        };
    const boost::function<void(const ros::MessageEvent<const rl_msgs::RLEnvSeedExperience>&)> on_seed =
        [this](const ros::MessageEvent<const rl_msgs::RLEnvSeedExperience>& e) {
          // Seeds count only until the first state-reward has been taken in.
          if (!seeds_checked_) seed_msgs_.push_back({*e.getMessage(), e.getPublisherName()});
        };
    const boost::function<void(const ros::MessageEvent<const rl_msgs::RLStateReward>&)> on_state =
        [this](const ros::MessageEvent<const rl_msgs::RLStateReward>& e) {
          states_.push_back({*e.getMessage(), e.getPublisherName()});
          have_first_state_ = true;
          last_heard_ = Clock::now();
        };
    description_sub_ = nh_->subscribe<rl_msgs::RLEnvDescription>("rl_env/rl_env_description", 1, on_description);
    seed_sub_ = nh_->subscribe<rl_msgs::RLEnvSeedExperience>("rl_env/rl_seed", 100000, on_seed);
    state_sub_ = nh_->subscribe<rl_msgs::RLStateReward>("rl_env/rl_state_reward", 100000, on_state);
    action_pub_ = nh_->advertise<rl_msgs::RLAction>("rl_agent/rl_action", 1000);
    info_pub_ = nh_->advertise<rl_msgs::RLExperimentInfo>("rl_agent/rl_experiment_info", 100);
    if (!pump_until([&] { return have_description_; }, connect_timeout_))
      throw tx::StateError("ros_env: no environment description on " + topic_description_ + " within " +
                           number(connect_timeout_) + " s (connect_timeout): is the environment node running (e.g. "
                           "'texplore ros-serve FILE.yaml') under the same ROS master and namespace?");
  }

  // Pumps the callback queue until `done()` or `seconds` passed; true when
  // done. ROS shutting down (rosnode kill, a node of the same name) ends the
  // wait with an error.
  template <class Done>
  bool pump_until(Done done, double seconds) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    while (!done()) {
      if (!ros::ok()) throw tx::StateError("ros_env: ROS shut down (the node was killed or replaced by one of the same name)");
      const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0) return false;
      queue_.callAvailable(ros::WallDuration(std::min(left, 0.05)));
    }
    return true;
  }

  // The seeds are what came before the first state-reward: wait for it, then
  // give seeds still in flight on their own connection a moment.
  void await_first_state() {
    if (seeds_checked_) return;
    if (!pump_until([&] { return have_first_state_; }, connect_timeout_))
      throw tx::StateError("ros_env: the environment on " + topic_description_ + " sent no state-reward on " +
                           topic_state_ + " within " + number(connect_timeout_) + " s (connect_timeout)");
    pump_until([] { return false; }, 0.05);
    seeds_checked_ = true;
    for (size_t i = 0; i < seed_msgs_.size(); ++i) seeds_.push_back(seed_of(seed_msgs_[i], i));
    seed_msgs_.clear();
  }

  // ---- what arrives ---------------------------------------------------------

  template <class M>
  struct From {
    M msg;
    std::string publisher;
  };

  tx::Error bad(const std::string& topic, const std::string& publisher, const std::string& what) const {
    return tx::Error(TX_ERR_INVALID_ARGUMENT, "ros_env: " + topic + " from " + publisher + ": " + what);
  }

  tx::EnvSpec spec_from_description(double discount, double rate, bool realtime) const {
    const rl_msgs::RLEnvDescription& d = description_;
    auto fail = [&](const std::string& what) { return bad(topic_description_, description_from_, what); };
    auto whole = [](double v, double lo, double hi) { return std::isfinite(v) && v == std::floor(v) && v >= lo && v <= hi; };
    if (!whole(d.num_states, 1, 100000))
      throw fail("num_states is " + number(d.num_states) + ", expected a whole number in [1, 100000]");
    if (!whole(d.num_actions, 1, 1000000))
      throw fail("num_actions is " + number(d.num_actions) + ", expected a whole number in [1, 1000000]");
    const size_t n = static_cast<size_t>(d.num_states);
    if (d.min_state_range.size() != n || d.max_state_range.size() != n)
      throw fail("min_state_range has " + std::to_string(d.min_state_range.size()) + " values and max_state_range " +
                 std::to_string(d.max_state_range.size()) + ", but num_states is " + std::to_string(n));
    tx::EnvSpec s;
    s.name = d.title.empty() ? "ros_env" : d.title;
    for (size_t i = 0; i < n; ++i) {
      const double lo = d.min_state_range[i], hi = d.max_state_range[i];
      if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
        throw fail("state " + std::to_string(i) + " has the range [" + number(lo) + ", " + number(hi) +
                   "], expected finite bounds with min <= max");
      if (integer_states_ && (lo != std::floor(lo) || hi != std::floor(hi)))
        throw fail("state " + std::to_string(i) + " has the range [" + number(lo) + ", " + number(hi) +
                   "], but integer_states is true");
      s.features.push_back({"state" + std::to_string(i), lo, hi, integer_states_});
    }
    for (size_t a = 0; a < static_cast<size_t>(d.num_actions); ++a) s.actions.push_back("action" + std::to_string(a));
    if (!std::isfinite(d.max_reward) || !std::isfinite(d.reward_range) || d.reward_range < 0)
      throw fail("max_reward " + number(d.max_reward) + " and reward_range " + number(d.reward_range) +
                 ": expected finite numbers, reward_range >= 0");
    s.reward_max = d.max_reward;
    s.reward_min = static_cast<double>(d.max_reward) - static_cast<double>(d.reward_range);
    s.discount = discount;
    s.episodic = d.episodic != 0;
    s.max_steps = max_steps_;
    s.action_rate_hz = rate;
    s.has_realtime = realtime;
    return s;
  }

  // A state (or seed state) as doubles, checked against the description.
  std::vector<double> state_of(const std::vector<float>& v, const std::string& topic, const std::string& publisher,
                               const std::string& field) const {
    if (v.size() != spec_.features.size())
      throw bad(topic, publisher, field + " has " + std::to_string(v.size()) + " values, but the description (" +
                                      topic_description_ + ") has num_states " +
                                      std::to_string(spec_.features.size()));
    std::vector<double> out(v.begin(), v.end());
    for (size_t i = 0; i < out.size(); ++i)
      if (!std::isfinite(out[i]))
        throw bad(topic, publisher, field + "[" + std::to_string(i) + "] is " + number(out[i]));
    return out;
  }

  tx::Experience seed_of(const From<rl_msgs::RLEnvSeedExperience>& m, size_t i) const {
    const std::string which = "seed " + std::to_string(i + 1);
    tx::Experience e;
    e.state = state_of(m.msg.from_state, topic_seed_, m.publisher, which + ": from_state");
    e.next_state = state_of(m.msg.to_state, topic_seed_, m.publisher, which + ": to_state");
    if (m.msg.action < 0 || static_cast<uint32_t>(m.msg.action) >= spec_.num_actions())
      throw bad(topic_seed_, m.publisher, which + ": action " + std::to_string(m.msg.action) + " is not in 0.." +
                                              std::to_string(spec_.num_actions() - 1));
    e.action = static_cast<uint32_t>(m.msg.action);
    if (!std::isfinite(m.msg.reward)) throw bad(topic_seed_, m.publisher, which + ": reward is " + number(m.msg.reward));
    e.reward = m.msg.reward;
    e.terminal = m.msg.terminal != 0;
    return e;
  }

  rl_msgs::RLStateReward take_state() {
    From<rl_msgs::RLStateReward> m = std::move(states_.front());
    states_.pop_front();
    last_publisher_ = m.publisher;
    return m.msg;
  }

  rl_msgs::RLStateReward next_state(const std::string& when) {
    if (!pump_until([&] { return !states_.empty(); }, timeout_)) throw silence(when);
    return take_state();
  }

  tx::Error silence(const std::string& when) const {
    return tx::Error(TX_ERR_STATE, "ros_env: no state-reward on " + topic_state_ + " for " + number(timeout_) +
                                       " s (timeout) " + when + ": the environment node stopped publishing");
  }

  void write(const rl_msgs::RLStateReward& m, double* observation) const {
    const std::vector<double> s = state_of(m.state, topic_state_, last_publisher_, "state");
    std::copy(s.begin(), s.end(), observation);
  }

  tx::StepResult count(const rl_msgs::RLStateReward& m, double* observation) {
    write(m, observation);
    if (!std::isfinite(m.reward)) throw bad(topic_state_, last_publisher_, "reward is " + number(m.reward));
    tx::StepResult r;
    r.reward = m.reward;
    r.terminated = m.terminal != 0;
    ++steps_;
    episode_return_ += r.reward;
    r.truncated = !r.terminated && max_steps_ != 0 && steps_ >= max_steps_;
    // Told at once, so the remote side starts the next episode while the
    // agent still learns from this one.
    if (r.terminated) report_episode();
    return r;
  }

  // ---- what goes out --------------------------------------------------------

  void send(uint32_t action) {
    // A message published before the environment's subscription has
    // connected is lost, and an environment may send its first state as
    // soon as this node subscribes: wait for the connection first.
    if (action_pub_.getNumSubscribers() == 0 &&
        !pump_until([&] { return action_pub_.getNumSubscribers() > 0; }, timeout_))
      throw tx::Error(TX_ERR_STATE, "ros_env: nothing subscribes to " + action_pub_.getTopic() + " within " +
                                        number(timeout_) + " s (timeout): the environment node does not take actions");
    rl_msgs::RLAction a;
    a.action = static_cast<int32_t>(action);
    action_pub_.publish(a);
    last_action_ = action;
  }

  void report_episode() {
    rl_msgs::RLExperimentInfo info;
    info.episode_number = static_cast<int32_t>(++episodes_);
    info.episode_reward = static_cast<float>(episode_return_);
    info.number_actions = static_cast<int32_t>(steps_);
    info_pub_.publish(info);
    reported_ = true;
  }

  double timeout_, connect_timeout_;
  bool integer_states_;
  uint32_t max_steps_;
  tx::EnvSpec spec_;

  ros::CallbackQueue queue_;
  std::unique_ptr<ros::NodeHandle> nh_;
  ros::Subscriber description_sub_, seed_sub_, state_sub_;
  ros::Publisher action_pub_, info_pub_;
  std::string topic_description_, topic_seed_, topic_state_;

  rl_msgs::RLEnvDescription description_;
  std::string description_from_;
  bool have_description_ = false, have_first_state_ = false, seeds_checked_ = false;
  std::vector<From<rl_msgs::RLEnvSeedExperience>> seed_msgs_;
  std::vector<tx::Experience> seeds_;
  std::deque<From<rl_msgs::RLStateReward>> states_;
  std::string last_publisher_;
  Clock::time_point last_heard_ = Clock::now();

  uint32_t steps_ = 0, episodes_ = 0, last_action_ = 0;
  uint64_t ticks_ = 0;
  double episode_return_ = 0;
  bool reported_ = false;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(RosEnv)
