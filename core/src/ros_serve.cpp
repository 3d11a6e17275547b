// `texplore ros-serve`: an environment plugin as a ROS 1 environment node
// speaking the book's rl_msgs interface (docs/ros.md).
//
// One thread serves; ROS's spinner thread only records what arrives (actions,
// experiment infos, agents connecting and leaving) in Inbox, except that in
// real time an action is latched into the env at once (realtime_submit is
// [any]). The protocol, per agent (= one trial of the experiment):
//   agent connects -> seeds, then the first state-reward of episode 1;
//   action -> the env steps (or, in real time, holds it until its next tick)
//   -> a state-reward; an episode ends by a terminal or truncated step or by
//   the agent's experiment info (its own step cap); the next episode starts
//   when the agent's experiment info for the ended one arrives.
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "rl_msgs/RLAction.h"
#include "rl_msgs/RLEnvDescription.h"
#include "rl_msgs/RLEnvSeedExperience.h"
#include "rl_msgs/RLExperimentInfo.h"
#include "rl_msgs/RLStateReward.h"
#include "texplore/core/ros_interface.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/handles.hpp"

namespace fs = std::filesystem;

namespace texplore {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// What ROS's thread hands the serving thread.
class Inbox {
 public:
  struct Action {
    int32_t action;
    Clock::time_point at;
  };

  // The agent is the node whose action comes first in a trial; actions
  // from any other node are dropped (and counted).
  void action(int32_t a, const std::string& from) {
    std::lock_guard<std::mutex> lock(m_);
    if (agent_.empty()) agent_ = from;
    if (from != agent_) {
      ++foreign_actions_;
      return;
    }
    const Action arrival{a, Clock::now()};
    if (latch_ && a >= 0 && static_cast<uint32_t>(a) < num_actions_) latch_(static_cast<uint32_t>(a));
    actions_.push_back(arrival);
    cv_.notify_all();
  }
  void info(const rl_msgs::RLExperimentInfo& i) {
    std::lock_guard<std::mutex> lock(m_);
    infos_.push_back(i);
    cv_.notify_all();
  }
  // Subscribers of the state-rewards come and go by node name: the agent,
  // and observers such as `rostopic echo`, whose leaving ends nothing.
  void joined(const std::string& node) {
    std::lock_guard<std::mutex> lock(m_);
    ++subscribers_[node];
    ++agents_;
    cv_.notify_all();
  }
  void left(const std::string& node) {
    std::lock_guard<std::mutex> lock(m_);
    if (agents_ > 0) --agents_;
    ++leaves_;
    if (--subscribers_[node] <= 0) subscribers_.erase(node);
    // Before its first action the agent is not known: the trial is over
    // when nobody is left.
    if (agent_.empty() ? agents_ == 0 : !subscribers_.count(agent_)) agent_gone_ = true;
    cv_.notify_all();
  }
  void new_trial() {
    std::lock_guard<std::mutex> lock(m_);
    agent_.clear();
    agent_gone_ = false;
    actions_.clear();
    infos_.clear();
  }
  void wake() { cv_.notify_all(); }

  // In real time, actions go into the env as they arrive (`num_actions`
  // bounds what is latched; the serving thread reports the others).
  void latch_into(std::function<void(uint32_t)> latch, uint32_t num_actions) {
    std::lock_guard<std::mutex> lock(m_);
    latch_ = std::move(latch);
    num_actions_ = num_actions;
  }

  // Waits until `ready()` (called under the lock) or the deadline.
  template <class Ready>
  void wait_until(Clock::time_point deadline, Ready ready) {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait_until(lock, deadline, [&] { return ready(); });
  }

  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Action> actions_;
  std::deque<rl_msgs::RLExperimentInfo> infos_;
  int agents_ = 0;
  uint64_t leaves_ = 0, foreign_actions_ = 0;
  bool agent_gone_ = false;
  std::string agent_;
  std::map<std::string, int> subscribers_;

 private:
  std::function<void(uint32_t)> latch_;
  uint32_t num_actions_ = 0;
};

struct LatencyLog {
  std::vector<double> us;
  std::optional<Clock::time_point> pending;  // a state-reward not answered yet
  void sent(Clock::time_point t) {
    if (!pending) pending = t;
  }
  void answered(Clock::time_point t) {
    if (!pending) return;
    us.push_back(std::chrono::duration<double, std::micro>(t - *pending).count());
    pending.reset();
  }
};

struct ServedEpisode {
  uint32_t trial = 0, episode = 0, steps = 0;
  double episode_return = 0;
  bool terminated = false;
  std::string ended_by;  // terminal, truncated, agent
  double wall_time_s = 0;
  uint64_t ticks = 0, held_ticks = 0;
  LatencySummary latency;
};

// episodes.csv (one row per finished episode, written as it finishes) and
// summary.json (rewritten after each), in a folder that is new, empty, or a
// ros-serve folder from before.
class ServedLog {
 public:
  ServedLog(const std::string& dir, const std::string& env_name, const std::string& mode) : dir_(dir) {
    if (dir.empty()) throw tx::Error(TX_ERR_INVALID_ARGUMENT, "ros-serve: empty output folder");
    std::error_code ec;
    if (fs::exists(dir, ec)) {
      if (!fs::is_directory(dir, ec)) throw tx::Error(TX_ERR_INVALID_ARGUMENT, dir + ": not a folder");
      const bool ours = fs::exists(fs::path(dir) / "summary.json", ec) && is_ours(dir);
      if (!fs::is_empty(dir, ec) && !ours)
        throw tx::Error(TX_ERR_INVALID_ARGUMENT,
                        dir + ": the folder holds files that are not a 'texplore ros-serve' log; not writing into it "
                              "(give another --output)");
    }
    fs::create_directories(dir, ec);
    if (ec) throw tx::Error(TX_ERR_INVALID_ARGUMENT, dir + ": cannot create the folder: " + ec.message());
    csv_.open(fs::path(dir) / "episodes.csv", std::ios::trunc);
    if (!csv_) throw tx::Error(TX_ERR_INVALID_ARGUMENT, dir + "/episodes.csv: cannot write");
    csv_ << "trial,episode,return,steps,terminated,ended_by,wall_time_s,ticks,held_ticks,act_latency_median_us,"
            "act_latency_p99_us,act_latency_max_us\n";
    csv_.flush();
    env_ = env_name;
    mode_ = mode;
    write_summary();
  }

  void add(const ServedEpisode& e) {
    episodes_.push_back(e);
    csv_ << e.trial << "," << e.episode << "," << std::setprecision(17) << e.episode_return << "," << e.steps << ","
         << (e.terminated ? 1 : 0) << "," << e.ended_by << "," << std::setprecision(6) << e.wall_time_s << ","
         << e.ticks << "," << e.held_ticks << "," << e.latency.median_us << "," << e.latency.p99_us << ","
         << e.latency.max_us << "\n";
    csv_.flush();
    if (!csv_) throw tx::Error(TX_ERR_INVALID_ARGUMENT, dir_ + "/episodes.csv: write failed (disk full?)");
    write_summary();
  }

  void finish(bool interrupted, const std::string& why) {
    interrupted_ = interrupted;
    why_ = why;
    write_summary();
  }

  const std::vector<ServedEpisode>& episodes() const { return episodes_; }

 private:
  static bool is_ours(const std::string& dir) {
    std::ifstream in(fs::path(dir) / "summary.json");
    std::stringstream s;
    s << in.rdbuf();
    return s.str().find("\"texplore\": \"ros-serve\"") != std::string::npos;
  }

  void write_summary() {
    std::vector<double> all;
    uint64_t ticks = 0, held = 0;
    for (const auto& e : episodes_) {
      ticks += e.ticks;
      held += e.held_ticks;
    }
    std::ostringstream j;
    j << "{\n  \"texplore\": \"ros-serve\",\n  \"env\": \"" << env_ << "\",\n  \"mode\": \"" << mode_
      << "\",\n  \"episodes\": " << episodes_.size() << ",\n  \"ticks\": " << ticks << ",\n  \"held_ticks\": " << held
      << ",\n  \"interrupted\": " << (interrupted_ ? "true" : "false") << ",\n  \"stopped_by\": \"" << why_
      << "\",\n  \"returns\": [";
    for (size_t i = 0; i < episodes_.size(); ++i) j << (i ? ", " : "") << std::setprecision(17) << episodes_[i].episode_return;
    j << "]\n}\n";
    const fs::path tmp = fs::path(dir_) / "summary.json.tmp";
    {
      std::ofstream out(tmp, std::ios::trunc);
      out << j.str();
      if (!out) throw tx::Error(TX_ERR_INVALID_ARGUMENT, dir_ + "/summary.json: write failed (disk full?)");
    }
    std::error_code ec;
    fs::rename(tmp, fs::path(dir_) / "summary.json", ec);
    if (ec) throw tx::Error(TX_ERR_INVALID_ARGUMENT, dir_ + "/summary.json: " + ec.message());
  }

  std::string dir_, env_, mode_, why_;
  std::ofstream csv_;
  std::vector<ServedEpisode> episodes_;
  bool interrupted_ = false;
};

rl_msgs::RLEnvDescription description_of(const tx::EnvSpec& s, bool stochastic) {
  rl_msgs::RLEnvDescription d;
  d.num_actions = static_cast<float>(s.num_actions());
  d.num_states = static_cast<float>(s.num_features());
  for (const auto& f : s.features) {
    d.min_state_range.push_back(static_cast<float>(f.min));
    d.max_state_range.push_back(static_cast<float>(f.max));
  }
  d.max_reward = static_cast<float>(s.reward_max);
  d.reward_range = static_cast<float>(s.reward_max - s.reward_min);
  d.stochastic = stochastic;
  d.episodic = s.episodic;
  d.title = s.name;
  return d;
}

rl_msgs::RLStateReward state_reward(const std::vector<double>& s, double reward, bool terminal) {
  rl_msgs::RLStateReward m;
  m.state.assign(s.begin(), s.end());
  m.reward = static_cast<float>(reward);
  m.terminal = terminal;
  return m;
}

// A parameter of the env choice as text ("" when absent): whether the
// served env is stochastic is its own business; the description tells it
// when the env says so in a `stochastic` parameter.
bool says_stochastic(const PluginChoice& env) {
  if (!env.params || env.params->type != TX_NODE_MAP) return true;
  for (size_t i = 0; i < env.params->keys.size(); ++i)
    if (env.params->keys[i] == "stochastic") return env.params->items[i]->scalar != "false";
  return true;
}

class Server {
 public:
  Server(const Config& cfg, const RosServeOptions& o) : cfg_(cfg), o_(o) {
    if (cfg.env.name == "ros_env")
      throw tx::Error(TX_ERR_INVALID_ARGUMENT, cfg.env.location + ": env: ros_env is the agent's side of the "
                                                                  "interface; ros-serve serves a local env plugin");
    Runtime::Options ro;
    ro.extra_paths = o.plugin_paths;
    runtime_ = std::make_unique<Runtime>(ro);
    load_config_plugins(*runtime_, cfg);
    env_obj_ = compose_env(runtime_->default_session(), cfg, trial_seed(cfg, 0));
    spec_ = tx::EnvRef(env_obj_).spec();
    realtime_ = cfg.architecture.type == ArchitectureType::rtmba && !cfg.architecture.deterministic;
    rate_hz_ = cfg.architecture.action_rate_hz > 0 ? cfg.architecture.action_rate_hz
               : spec_.action_rate_hz > 0          ? spec_.action_rate_hz
                                                   : 10.0;
    env_clock_ = realtime_ && tx::EnvRef(env_obj_).has_realtime();
  }

  RosServeOutcome run() {
    connect();
    std::ostringstream mode;
    if (!realtime_) mode << "one step per action";
    else if (env_clock_) mode << "real time on the env's own clock";
    else mode << "real time at " << rate_hz_ << " Hz, the last action held";
    log_ = std::make_unique<ServedLog>(o_.output, spec_.name, mode.str());
    say_what_is_served(mode.str());
    RosServeOutcome out;
    std::string why = "done";
    try {
      for (uint32_t trial = 0; trial < cfg_.experiment.trials;) {
        const Served r = serve_trial(trial);
        if (r == Served::stopped) break;
        if (r == Served::no_show) continue;  // the same trial for the next agent
        ++out.trials;
        ++trial;
      }
    } catch (...) {
      log_->finish(true, "error");
      shutdown();
      throw;
    }
    out.episodes = log_->episodes().size();
    out.interrupted = out.trials < cfg_.experiment.trials;
    if (out.interrupted) why = stop_reason();
    log_->finish(out.interrupted, why);
    shutdown();
    uint64_t foreign = 0;
    {
      std::lock_guard<std::mutex> lock(inbox_.m_);
      foreign = inbox_.foreign_actions_;
    }
    if (foreign)
      *o_.out << "ros-serve: note: " << foreign << " actions on " << topic_action_
              << " came from other nodes than the agent of their trial and were ignored\n";
    *o_.out << "ros-serve: " << out.episodes << " episodes of " << out.trials << " trial" << (out.trials == 1 ? "" : "s")
            << " served" << (out.interrupted ? " (" + why + ")" : "") << "; " << o_.output << "/episodes.csv, "
            << o_.output << "/summary.json\n";
    return out;
  }

 private:
  // ---- ROS ------------------------------------------------------------------

  void connect() {
    if (!ros::isInitialized()) {
      int argc = 0;
      ros::init(argc, nullptr, o_.node_name, ros::init_options::NoSigintHandler);
    }
    ros::master::setRetryTimeout(ros::WallDuration(2.0));
    if (!ros::master::check())
      throw tx::Error(TX_ERR_STATE, "ros-serve: no ROS master answers at " + ros::master::getURI() +
                                        " (ROS_MASTER_URI); start one first (rosmaster --core, or roscore)");
    std::string ns;
    if (cfg_.ros && cfg_.ros->type == TX_NODE_MAP)
      for (size_t i = 0; i < cfg_.ros->keys.size(); ++i)
        if (cfg_.ros->keys[i] == "namespace") ns = cfg_.ros->items[i]->scalar;
    nh_ = std::make_unique<ros::NodeHandle>(ns);
    description_pub_ = nh_->advertise<rl_msgs::RLEnvDescription>("rl_env/rl_env_description", 1, true);
    seed_pub_ = nh_->advertise<rl_msgs::RLEnvSeedExperience>("rl_env/rl_seed", 100000);
    ros::AdvertiseOptions state_opts = ros::AdvertiseOptions::create<rl_msgs::RLStateReward>(
        "rl_env/rl_state_reward", 1000,
        [this](const ros::SingleSubscriberPublisher& p) { inbox_.joined(p.getSubscriberName()); },
        [this](const ros::SingleSubscriberPublisher& p) { inbox_.left(p.getSubscriberName()); }, ros::VoidConstPtr(),
        nullptr);
    state_pub_ = nh_->advertise(state_opts);
    const boost::function<void(const ros::MessageEvent<const rl_msgs::RLAction>&)> on_action =
        [this](const ros::MessageEvent<const rl_msgs::RLAction>& e) {
          inbox_.action(e.getMessage()->action, e.getPublisherName());
        };
    const boost::function<void(const rl_msgs::RLExperimentInfo::ConstPtr&)> on_info =
        [this](const rl_msgs::RLExperimentInfo::ConstPtr& m) { inbox_.info(*m); };
    action_sub_ = nh_->subscribe<rl_msgs::RLAction>("rl_agent/rl_action", 1000, on_action);
    info_sub_ = nh_->subscribe("rl_agent/rl_experiment_info", 1000, on_info);
    topic_action_ = nh_->resolveName("rl_agent/rl_action");
    topic_state_ = nh_->resolveName("rl_env/rl_state_reward");
    description_pub_.publish(description_of(spec_, says_stochastic(cfg_.env)));
    spinner_ = std::make_unique<ros::AsyncSpinner>(1);
    spinner_->start();
  }

  void shutdown() {
    if (spinner_) spinner_->stop();
    inbox_.latch_into(nullptr, 0);
  }

  void say_what_is_served(const std::string& mode) {
    bool integer = !spec_.features.empty();
    for (const auto& f : spec_.features) integer = integer && f.is_integer;
    *o_.out << "ros-serve: serving " << spec_.name << " (" << spec_.num_features() << " state features, "
            << spec_.num_actions() << " actions; " << mode << ") on " << nh_->resolveName("rl_env") << " and "
            << nh_->resolveName("rl_agent") << " at " << ros::master::getURI() << "\n"
            << "ros-serve: what the description does not carry, for the agent's ros: block: {discount: "
            << spec_.discount << ", integer_states: " << (integer ? "true" : "false")
            << ", max_steps: " << spec_.max_steps << "}\n"
            << "ros-serve: " << cfg_.experiment.trials << " trial" << (cfg_.experiment.trials == 1 ? "" : "s") << " x "
            << cfg_.experiment.episodes << " episodes; waiting for an agent (Ctrl-C stops)\n";
    o_.out->flush();
  }

  bool stopping() const { return (o_.stop && o_.stop->load()) || !ros::ok(); }
  std::string stop_reason() const { return !ros::ok() ? "ROS shut down" : "interrupted"; }

  // ---- trials and episodes ----------------------------------------------------

  // served: the trial ran; no_show: the agent left before its first action
  // (e.g. 'texplore run' checking its configuration, which connects and
  // leaves), so the trial is served again, from a new env, to the next one.
  enum class Served { served, no_show, stopped };

  Served serve_trial(uint32_t trial) {
    if (!await_agent()) return Served::stopped;
    const uint64_t seed = trial_seed(cfg_, trial);
    env_obj_ = compose_env(runtime_->default_session(), cfg_, seed);
    env_tick_ = 0;
    tx::EnvRef env(env_obj_);
    inbox_.new_trial();
    if (cfg_.experiment.seed_experiences) {
      for (const tx::Experience& e : env.seed_experiences(spec_.num_features())) {
        rl_msgs::RLEnvSeedExperience m;
        m.from_state.assign(e.state.begin(), e.state.end());
        m.action = static_cast<int32_t>(e.action);
        m.to_state.assign(e.next_state.begin(), e.next_state.end());
        m.reward = static_cast<float>(e.reward);
        m.terminal = e.terminal;
        seed_pub_.publish(m);
      }
      // Seeds and states travel on connections of their own: a moment for
      // the seeds to be read before the first state.
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    *o_.out << "ros-serve: trial " << trial + 1 << ": agent connected\n";
    o_.out->flush();
    for (uint32_t ep = 0; ep < cfg_.experiment.episodes; ++ep) {
      ServedEpisode rec;
      rec.trial = trial;
      rec.episode = ep;
      const Outcome r = serve_episode(env, episode_seed(seed, ep), rec);
      if (r == Outcome::stopped) return Served::stopped;
      if (r == Outcome::agent_left) {
        if (ep == 0 && rec.steps == 0 && !answered_) {
          *o_.out << "ros-serve: trial " << trial + 1 << ": the agent left before acting; waiting for the next\n";
          return Served::no_show;
        }
        break;
      }
      log_->add(rec);
      if (r == Outcome::agent_left_after) break;
    }
    // The trial ends when its agent leaves (a next one may be waiting).
    while (!stopping() && !agent_gone())
      inbox_.wait_until(Clock::now() + std::chrono::milliseconds(50), [&] { return inbox_.agent_gone_; });
    if (stopping()) return Served::stopped;
    *o_.out << "ros-serve: trial " << trial + 1 << ": agent left\n";
    o_.out->flush();
    return Served::served;
  }

  bool agent_gone() {
    std::lock_guard<std::mutex> lock(inbox_.m_);
    return inbox_.agent_gone_;
  }

  // Waits for an agent subscribed to the state-rewards and publishing
  // actions, and a moment longer for its other connections.
  bool await_agent() {
    for (;;) {
      if (stopping()) return false;
      bool joined = false;
      inbox_.wait_until(Clock::now() + std::chrono::milliseconds(100), [&] { return inbox_.agents_ > 0 || stopping(); });
      {
        std::lock_guard<std::mutex> lock(inbox_.m_);
        joined = inbox_.agents_ > 0;
      }
      if (!joined) continue;
      const auto until = Clock::now() + std::chrono::seconds(1);
      while (!stopping() && Clock::now() < until &&
             (action_sub_.getNumPublishers() == 0 || info_sub_.getNumPublishers() == 0 ||
              (cfg_.experiment.seed_experiences && seed_pub_.getNumSubscribers() == 0)))
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (action_sub_.getNumPublishers() == 0) continue;  // not an agent (e.g. rostopic echo)
      // An agent that stays: one that leaves at once (a configuration
      // check) is not served.
      uint64_t leaves = 0;
      {
        std::lock_guard<std::mutex> lock(inbox_.m_);
        leaves = inbox_.leaves_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      std::lock_guard<std::mutex> lock(inbox_.m_);
      if (inbox_.leaves_ != leaves || inbox_.agents_ == 0) continue;
      answered_ = false;
      return !stopping();
    }
  }

  enum class Outcome { finished, agent_left_after, agent_left, stopped };

  // The time is taken before the message goes: an answer can come back
  // before this thread runs again (publishing wakes ROS's threads).
  Clock::time_point publish(const rl_msgs::RLStateReward& m, LatencyLog& lat) {
    const auto t = Clock::now();
    lat.sent(t);
    state_pub_.publish(m);
    return t;
  }

  void refuse(int32_t a) {
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, "ros-serve: " + topic_action_ + ": action " + std::to_string(a) +
                                                 " is out of range: env '" + spec_.name + "' has " +
                                                 std::to_string(spec_.num_actions()) + " actions (0.." +
                                                 std::to_string(spec_.num_actions() - 1) + ")");
  }

  Outcome serve_episode(const tx::EnvRef& env, uint64_t seed, ServedEpisode& rec) {
    const auto t0 = Clock::now();
    std::vector<double> s(spec_.num_features());
    env.reset(seed, s.data());
    LatencyLog lat;
    publish(state_reward(s, 0, false), lat);
    Outcome out = realtime_ ? (env_clock_ ? env_clock_episode(env, rec, lat) : own_clock_episode(env, rec, lat))
                            : stepped_episode(env, rec, lat);
    rec.latency = summarize_latencies(lat.us);
    rec.wall_time_s = seconds_between(t0, Clock::now());
    if (out != Outcome::finished) return out;
    if (rec.ended_by == "agent") return Outcome::finished;
    // The next episode starts on the agent's word that this one ended.
    bool left = false;
    for (;;) {
      if (stopping()) return Outcome::stopped;
      std::unique_lock<std::mutex> lock(inbox_.m_);
      inbox_.cv_.wait_for(lock, std::chrono::milliseconds(50),
                          [&] { return !inbox_.infos_.empty() || inbox_.agent_gone_; });
      if (!inbox_.infos_.empty()) {
        inbox_.infos_.pop_front();
        inbox_.actions_.clear();  // sent before the agent saw the episode end
        break;
      }
      if (inbox_.agent_gone_) {
        left = true;
        break;
      }
    }
    return left ? Outcome::agent_left_after : Outcome::finished;
  }

  // What ended the wait for the agent: an action, its experiment info, its
  // leaving, or a stop.
  enum class Heard { action, info, left, stop, nothing };

  Heard listen(Clock::time_point until, Inbox::Action& a) {
    std::unique_lock<std::mutex> lock(inbox_.m_);
    for (;;) {
      if (!inbox_.infos_.empty()) {
        inbox_.infos_.pop_front();
        return Heard::info;
      }
      if (!inbox_.actions_.empty()) {
        a = inbox_.actions_.front();
        inbox_.actions_.pop_front();
        return Heard::action;
      }
      if (inbox_.agent_gone_) return Heard::left;
      if ((o_.stop && o_.stop->load()) || !ros::ok()) return Heard::stop;
      const auto slice = std::min(until, Clock::now() + std::chrono::milliseconds(50));
      inbox_.cv_.wait_until(lock, slice);
      if (Clock::now() >= until) return Heard::nothing;
    }
  }

  void count_step(ServedEpisode& rec, const tx::StepResult& r) {
    rec.episode_return += r.reward;
    ++rec.steps;
    if (r.terminated) rec.ended_by = "terminal";
    else if (r.truncated) rec.ended_by = "truncated";
    rec.terminated = r.terminated;
  }

  Outcome stepped_episode(const tx::EnvRef& env, ServedEpisode& rec, LatencyLog& lat) {
    std::vector<double> s(spec_.num_features());
    for (;;) {
      Inbox::Action a{};
      switch (listen(Clock::time_point::max(), a)) {
        case Heard::info: rec.ended_by = "agent"; return Outcome::finished;
        case Heard::left: return Outcome::agent_left;
        case Heard::stop: return Outcome::stopped;
        case Heard::nothing: continue;
        case Heard::action: break;
      }
      if (a.action < 0 || static_cast<uint32_t>(a.action) >= spec_.num_actions()) refuse(a.action);
      lat.answered(a.at);
      answered_ = true;
      const tx::StepResult r = env.step(static_cast<uint32_t>(a.action), s.data());
      count_step(rec, r);
      publish(state_reward(s, r.reward, r.terminated), lat);
      if (r.terminated || r.truncated) return Outcome::finished;
    }
  }

  // Drains the actions that arrived: the newest is what the env holds next.
  // Returns whether any arrived.
  bool take_actions(LatencyLog& lat, uint32_t& held, bool& info, bool& left) {
    std::optional<Clock::time_point> newest;
    return take_actions(lat, held, info, left, newest);
  }
  bool take_actions(LatencyLog& lat, uint32_t& held, bool& info, bool& left,
                    std::optional<Clock::time_point>& newest) {
    std::lock_guard<std::mutex> lock(inbox_.m_);
    bool any = false;
    while (!inbox_.actions_.empty()) {
      const Inbox::Action a = inbox_.actions_.front();
      inbox_.actions_.pop_front();
      if (a.action < 0 || static_cast<uint32_t>(a.action) >= spec_.num_actions()) refuse(a.action);
      lat.answered(a.at);
      held = static_cast<uint32_t>(a.action);
      newest = a.at;
      any = true;
      answered_ = true;
    }
    if (!inbox_.infos_.empty()) {
      inbox_.infos_.pop_front();
      info = true;
    }
    left = inbox_.agent_gone_;
    return any;
  }

  // Real time on ros-serve's clock: every period the env steps with the last
  // action that arrived (held when none did).
  Outcome own_clock_episode(const tx::EnvRef& env, ServedEpisode& rec, LatencyLog& lat) {
    std::vector<double> s(spec_.num_features());
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz_));
    auto next = Clock::now() + period;
    uint32_t held = 0;
    for (;;) {
      inbox_.wait_until(next, [&] { return stopping(); });
      if (stopping()) return Outcome::stopped;
      bool info = false, left = false;
      if (!take_actions(lat, held, info, left)) ++rec.held_ticks;
      if (left) return Outcome::agent_left;
      if (info) {
        rec.ended_by = "agent";
        return Outcome::finished;
      }
      const tx::StepResult r = env.step(held, s.data());
      ++rec.ticks;
      count_step(rec, r);
      publish(state_reward(s, r.reward, r.terminated), lat);
      if (r.terminated || r.truncated) return Outcome::finished;
      next += period;
    }
  }

  // Real time on the env's own clock (its realtime mode): actions are latched
  // into it as they arrive; every tick goes out.
  Outcome env_clock_episode(const tx::EnvRef& env, ServedEpisode& rec, LatencyLog& lat) {
    std::vector<double> s(spec_.num_features());
    inbox_.latch_into([env](uint32_t a) { env.realtime_submit(a); }, spec_.num_actions());
    struct Unlatch {
      Server* self;
      const tx::EnvRef& env;
      ~Unlatch() {
        self->inbox_.latch_into(nullptr, 0);
        env.realtime_stop();
      }
    } unlatch{this, env};
    env.realtime_start();
    uint64_t& tick = env_tick_;
    const uint64_t wait_ns = static_cast<uint64_t>(1e9 / rate_hz_);
    uint32_t held = 0;
    // A tick is held when no action arrived between the previous
    // state-reward and it (the env applied the one before).
    auto published = lat.pending ? *lat.pending : Clock::now();  // the start state's
    std::optional<Clock::time_point> newest_action;
    for (;;) {
      if (stopping()) return Outcome::stopped;
      bool info = false, left = false;
      take_actions(lat, held, info, left, newest_action);
      if (left) return Outcome::agent_left;
      if (info) {
        rec.ended_by = "agent";
        return Outcome::finished;
      }
      tx::StepResult r;
      uint32_t applied = 0;
      const uint64_t before = tick;
      if (!env.realtime_wait(wait_ns, tick, s.data(), r, applied)) continue;
      const auto ticked_at = Clock::now();
      take_actions(lat, held, info, left, newest_action);
      rec.ticks += tick - before;
      if (!newest_action || *newest_action <= published || *newest_action > ticked_at) ++rec.held_ticks;
      count_step(rec, r);
      published = publish(state_reward(s, r.reward, r.terminated), lat);
      if (r.terminated || r.truncated) return Outcome::finished;
      if (left) return Outcome::agent_left;
      if (info) {
        rec.ended_by = "agent";
        return Outcome::finished;
      }
    }
  }

  const Config& cfg_;
  const RosServeOptions& o_;
  std::unique_ptr<Runtime> runtime_;
  tx::Object env_obj_;
  uint64_t env_tick_ = 0;  // the env's tick numbers grow over its lifetime
  tx::EnvSpec spec_;
  bool realtime_ = false, env_clock_ = false;
  double rate_hz_ = 10;
  std::unique_ptr<ServedLog> log_;

  Inbox inbox_;
  bool answered_ = false;  // the trial's agent has sent an action
  std::unique_ptr<ros::NodeHandle> nh_;
  ros::Publisher description_pub_, seed_pub_, state_pub_;
  ros::Subscriber action_sub_, info_sub_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  std::string topic_action_, topic_state_;
};

}  // namespace

RosServeOutcome serve_ros_environment(const Config& config, const RosServeOptions& options) {
  Server server(config, options);
  return server.run();
}

}  // namespace texplore
