// Vehicle Velocity Control (book Sections 2.4, 5.1.1-5.4.1 and 5.6, Tables
// 2.3/B.1/B.7; docs/domains/vehicle_velocity.md), with the real-time mode of the book's RTMBA
// experiments (Chapter 3): the world advances on its own clock whether or not
// the agent has answered.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "../common/seed_experience.hpp"
#include "texplore/sdk.hpp"

namespace {

constexpr double kGravity = 9.81;
constexpr double kMaxVel = 12.0, kMaxThrottle = 0.4, kMaxBrake = 1.0;
constexpr double kCoastVel = 3.1;
enum Action : uint32_t { NO_OP = 0, ACC_UP = 1, ACC_DOWN = 2, BRAKE_UP = 3, BRAKE_DOWN = 4 };

// Observed and hidden state (docs/domains/vehicle_velocity.md).
struct Car {
  double target_vel = 0, vel = 0;
  double throttle_target = 0, brake_target = 0;  // T, B: what the agent observes
  double throttle = 0, brake = 0;                // theta, beta: the true pedals
  double brake_rate = 0;                         // u: brake actuator rate (lag only)
};

struct Config {
  std::string targets;
  std::vector<double> velocities;  // [start CURR-VEL, DES-VEL], or empty: from `targets`
  bool brake_lag = true;
  double lag_rate = 0.3, lag_gain = 3.0;
  bool book_order = true;  // observation: BRAKE before ACCELERATOR
  bool code_pedals = false;
  std::string seeds;
  double period_ms = 100;
  bool hold_action = true;
};

class VehicleVelocity : public tx::Env {
 public:
  explicit VehicleVelocity(const tx::Context& ctx)
      : seed_(ctx.seed()), clock_(tx::read_max_steps(ctx.params())) {
    const tx::Params& p = ctx.params();
    cfg_.targets = p.get_string("targets");
    cfg_.velocities = p.get_real_list("velocities");
    if (!cfg_.velocities.empty()) {
      if (cfg_.velocities.size() != 2) p.fail("velocities", "expected [start CURR-VEL, DES-VEL] or []");
      for (double v : cfg_.velocities)
        if (!(v >= 0 && v <= kMaxVel)) p.fail("velocities", "velocities must lie in [0, 12] m/s");
      if (cfg_.targets != "random")
        p.fail("targets", "'" + cfg_.targets + "' conflicts with velocities (give one or the other)");
    }
    cfg_.brake_lag = p.get_bool("brake_lag");
    cfg_.lag_rate = p.get_real("brake_lag_rate");
    cfg_.lag_gain = p.get_real("brake_lag_gain");
    cfg_.book_order = p.get_string("feature_order") == "book";
    cfg_.code_pedals = p.get_string("pedal_step") == "code";
    cfg_.seeds = p.get_string("seeds");
    cfg_.period_ms = p.get_real("realtime_period_ms");
    cfg_.hold_action = p.get_string("realtime_hold") == "action";
    double obs[4];
    reset(ctx.seed(), obs);
  }

  // A copy is never running, whatever the original does.
  VehicleVelocity(const VehicleVelocity& o) : tx::Env(o) {
    std::lock_guard<std::mutex> lock(o.m_);
    cfg_ = o.cfg_;
    seed_ = o.seed_;
    rng_ = o.rng_;
    car_ = o.car_;
    clock_ = o.clock_;
    latched_ = o.latched_;
    fresh_ = o.fresh_;
    tick_ = o.tick_;
    last_ = o.last_;
  }
  VehicleVelocity& operator=(const VehicleVelocity&) = delete;
  ~VehicleVelocity() override { realtime_stop(); }

  static tx::Info info() {
    return {
        "vehicle_velocity", "1.0.0",
        "Vehicle Velocity Control of the book's Section 2.4 (Tables 2.3/B.1/B.7; "
        "docs/domains/vehicle_velocity.md): "
        "4 continuous features DES-VEL and CURR-VEL (m/s, [0, 12]), BRAKE ([0, 1]) and "
        "ACCELERATOR ([0, 0.4]), the DESIRED pedal positions; actions NO-OP, ACC-UP, ACC-DOWN, "
        "BRAKE-UP, BRAKE-DOWN move them by 0.1 (and release the other pedal). Reward "
        "-10 |CURR-VEL - DES-VEL| from the state before the step; 10 Hz (dt = 0.1 s): the "
        "brake actuator (second-order lag, u <- 0.7u + 0.9(B - beta), beta <- beta + u/10 with "
        "the old u) then the throttle (no lag) move towards their targets, then "
        "v <- clip(v + (9.81 (theta - beta) + 0.01 (3.1^2 - v^2))/10, 0, 12), then the action "
        "changes the targets, so an action shows in the velocity two observations later. No "
        "terminal state: episodes are exactly 100 steps (truncated). Start: T ~ U{0..4}/10, "
        "B = 0. [CHOICE] `targets: random` (DES-VEL, CURR-VEL ~ U{0..11}, the code's "
        "carrandom) for the simulated experiments, chosen from the book's state "
        "counts; `2to5` is the book's physical-car task of Section 5.6 (absent from the code), "
        "`2to7`/`7to2` the code's fixed pairs. Brake lag on by default as in the book's "
        "experiments (the code needs --lag). [DISAGREE] Feature order: the book's DES-VEL, "
        "CURR-VEL, BRAKE, ACCELERATOR by default; `feature_order: code` puts ACCELERATOR "
        "before BRAKE. Pedal targets are rounded to 0.1 (the intended behaviour); "
        "`pedal_step: code` reproduces the code's float truncation (BRAKE-DOWN from 1.0 gives "
        "0.8, from 0.8 gives 0.6). [DISAGREE] No seeds, as the book says; `seeds: code` gives "
        "the code's 25 random ones (drawn from a stream of the object's seed). Discount 0.95 "
        "(book). Real-time mode: realtime_start() runs a thread on std::chrono::steady_clock "
        "that applies, every `realtime_period_ms` of wall time, the last submitted action (the "
        "previous one is held when none arrived; `realtime_hold: pedals` applies NO-OP "
        "instead), one 0.1 s simulated step per tick; before any submission it applies NO-OP. "
        "Tick numbers grow over the object's lifetime; realtime_wait reports the newest tick "
        "(a slow caller sees gaps in the numbers). The clock stops by itself on the tick that "
        "ends the episode; realtime_wait then returns at once with no tick. step and reset "
        "are refused while the clock runs.",
        {tx::param::string("targets", "random",
                           "Target and start velocities: random = DES-VEL and CURR-VEL each "
                           "~ U{0..11} m/s per episode (the code's carrandom "
                           "[CHOICE]); 2to5 = from 2 to 5 m/s (the book's physical car, Section "
                           "5.6, Table B.7); 2to7 and 7to2 = the code's car2to7 / car7to2.")
             .one_of("random|2to5|2to7|7to2"),
         tx::param::real_list("velocities", "[]",
                              "A fixed task instead of `targets`: [start CURR-VEL, DES-VEL] in m/s, "
                              "each in [0, 12], e.g. [3, 9]. [] = from `targets`."),
         tx::param::boolean("brake_lag", "true",
                            "Model the brake actuator's second-order lag (the book's "
                            "experiments; the code's --lag). false = the brake reaches its "
                            "target at once."),
         tx::param::real("brake_lag_rate", "0.3",
                         "The lag's rate r in u <- u + r (g (B - beta) - u) (the code's 0.3); "
                         "smaller = a more sluggish brake.")
             .range(0.0, 1.0),
         tx::param::real("brake_lag_gain", "3.0",
                         "The lag's gain g in u <- u + r (g (B - beta) - u) (the code's 3.0).")
             .range(0.0, 100.0),
         tx::param::string("feature_order", "book",
                           "book: DES-VEL, CURR-VEL, BRAKE, ACCELERATOR (Table B.1); code: "
                           "DES-VEL, CURR-VEL, ACCELERATOR, BRAKE.")
             .one_of("book|code"),
         tx::param::string("pedal_step", "round",
                           "round: pedal targets move in exact steps of 0.1 (the intended "
                           "behaviour); code: the code's single-precision truncation "
                           "(BRAKE-DOWN from 1.0 gives 0.8, from 0.8 gives 0.6).")
             .one_of("round|code"),
         tx::param::string("seeds", "book",
                           "book = none (\"none of the algorithms are given ... seed "
                           "transitions\"); none = none; code = the code's 25: for i = 0..24, "
                           "CURR-VEL ~ U[0, 11), with probability 0.5 ACCELERATOR ~ U{0..4}/10 "
                           "(BRAKE 0) else BRAKE ~ U{0..9}/10 (ACCELERATOR 0), the episode's "
                           "DES-VEL, true pedals at their targets, action i mod 5, one step.")
             .one_of("book|code|none"),
         tx::max_steps_param("100",
                                "Episode length in steps (book and code: 100 = 10 s at 10 Hz); the "
                                "last step is truncated. 0 = endless (as the ROS nodes)."),
         tx::param::real("realtime_period_ms", "100",
                         "Wall-clock period of the real-time mode in milliseconds (book: 10 Hz "
                         "= 100 ms). Each tick is one 0.1 s simulated step whatever the period, "
                         "so a short period (e.g. 5) runs the car faster than real time. The "
                         "spec's action_rate_hz is 1000 / period.")
             .range(0.1, 60000),
         tx::param::string("realtime_hold", "action",
                           "What a tick applies when no action was submitted since the previous "
                           "tick: action = the last submitted action again (the ABI's 'holds "
                           "the last submitted action'); pedals = NO-OP, i.e. the pedal targets "
                           "stay where they are.")
             .one_of("action|pedals")}};
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_);
    const tx::Feature brake{"BRAKE", 0, kMaxBrake, false}, acc{"ACCELERATOR", 0, kMaxThrottle, false};
    s.features = {{"DES-VEL", 0, kMaxVel, false}, {"CURR-VEL", 0, kMaxVel, false}};
    if (cfg_.book_order) s.features.insert(s.features.end(), {brake, acc});
    else s.features.insert(s.features.end(), {acc, brake});
    s.actions = {"NO-OP", "ACC-UP", "ACC-DOWN", "BRAKE-UP", "BRAKE-DOWN"};
    s.reward_min = -120;  // -10 * 12, as the code reports
    s.reward_max = 0;
    s.discount = 0.95;  // Section 5.1.1
    s.action_rate_hz = 1000.0 / cfg_.period_ms;
    s.has_realtime = true;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    std::unique_lock<std::mutex> lock(m_);
    refuse_while_running(lock, "reset");
    rng_ = tx::Rng(seed);
    Car c;
    if (!cfg_.velocities.empty()) {
      c.vel = cfg_.velocities[0];
      c.target_vel = cfg_.velocities[1];
    } else if (cfg_.targets == "random") {
      c.target_vel = static_cast<double>(rng_.uniform_int(0, 11));
      c.vel = static_cast<double>(rng_.uniform_int(0, 11));
    } else if (cfg_.targets == "2to5") {
      c.target_vel = 5, c.vel = 2;
    } else if (cfg_.targets == "2to7") {
      c.target_vel = 7, c.vel = 2;
    } else {
      c.target_vel = 2, c.vel = 7;
    }
    c.throttle_target = tenths(rng_.uniform_int(0, 4));
    c.brake_target = 0;
    c.throttle = c.throttle_target;
    c.brake = 0;
    c.brake_rate = 0;
    car_ = c;
    clock_.start();
    latched_ = NO_OP;
    fresh_ = false;
    write(car_, observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    std::unique_lock<std::mutex> lock(m_);
    refuse_while_running(lock, "step");
    clock_.check_can_step("vehicle_velocity");
    const tx::StepResult r = advance(action);
    write(car_, observation);
    return r;
  }

  std::vector<tx::Experience> seed_experiences() override {
    if (cfg_.seeds != "code") return {};
    double target;
    {
      std::lock_guard<std::mutex> lock(m_);
      target = car_.target_vel;
    }
    tx::Rng rng = txenv::seed_rng(seed_);
    std::vector<tx::Experience> out;
    for (uint32_t i = 0; i < 25; ++i) {
      Car c;
      c.target_vel = target;
      c.vel = rng.uniform(0, 11);
      if (rng.bernoulli(0.5)) c.throttle_target = tenths(rng.uniform_int(0, 4));
      else c.brake_target = tenths(rng.uniform_int(0, 9));
      c.throttle = c.throttle_target;
      c.brake = c.brake_target;
      const uint32_t action = i % 5;
      out.push_back(txenv::experience_through(
          c, action,
          [this](const Car& x) {
            std::vector<double> o(4);
            write(x, o.data());
            return o;
          },
          [&](Car& x) {
            tx::StepResult r;  // never terminal
            r.reward = transition(x, action);
            return r;
          }));
    }
    return out;
  }

  // ------------------------------------------------------------ real time --

  void realtime_start() override {
    std::unique_lock<std::mutex> lock(m_);
    if (running_) throw tx::StateError("vehicle_velocity: the real-time clock is already running");
    join_finished(lock);
    if (clock_.over())
      throw tx::StateError("vehicle_velocity: the episode is over; call reset before realtime_start");
    running_ = true;
    stop_ = false;
    thread_ = std::thread([this] { clock_loop(); });
  }

  void realtime_submit(uint32_t action) override {
    std::lock_guard<std::mutex> lock(m_);
    latched_ = action;
    fresh_ = true;
  }

  bool realtime_wait(uint64_t timeout_ns, uint64_t& tick, double* observation,
                     tx::StepResult& result, uint32_t& applied_action) override {
    // A day stands for "forever" and keeps the deadline from overflowing.
    const uint64_t capped = std::min<uint64_t>(timeout_ns, 86400ull * 1000000000ull);
    std::unique_lock<std::mutex> lock(m_);
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::nanoseconds(static_cast<int64_t>(capped));
    // Returns at once when the clock is not running (never started, stopped,
    // or stopped by itself at the end of the episode).
    tick_cv_.wait_until(lock, deadline, [&] { return tick_ > tick || !running_; });
    if (tick_ <= tick) return false;
    tick = tick_;
    std::copy(last_.obs, last_.obs + 4, observation);
    result = last_.result;
    applied_action = last_.action;
    return true;
  }

  void realtime_stop() override {
    std::unique_lock<std::mutex> lock(m_);
    if (!thread_.joinable()) return;
    stop_ = true;
    stop_cv_.notify_all();
    lock.unlock();
    thread_.join();
    lock.lock();
    running_ = false;
    tick_cv_.notify_all();
  }

 private:
  struct Tick {
    double obs[4] = {0, 0, 0, 0};
    tx::StepResult result;
    uint32_t action = NO_OP;
  };

  double tenths(int64_t k) const {
    return cfg_.code_pedals ? static_cast<double>(static_cast<float>(k) / 10.0f) : k / 10.0;
  }

  // A pedal target after adding `delta`: clipped, then put on the 0.1 grid.
  double pedal(double current, double delta, double hi) const {
    if (cfg_.code_pedals) {
      // The code keeps pedals in single precision and truncates to one
      // decimal; the float rounding makes 1.0 -> 0.8 and 0.8 -> 0.6 (1.2).
      float t = static_cast<float>(current + delta);
      t = std::clamp(t, 0.0f, static_cast<float>(hi));
      return static_cast<float>(std::floor(static_cast<double>(t) * 10.0) / 10.0);
    }
    return std::round(std::clamp(current + delta, 0.0, hi) * 10.0) / 10.0;
  }

  // One 0.1 s step in the order of docs/domains/vehicle_velocity.md; returns the reward.
  double transition(Car& c, uint32_t action) const {
    const double reward = -10.0 * std::fabs(c.vel - c.target_vel);
    if (cfg_.brake_lag) {
      const double d_brake = c.brake_rate / 10.0;  // old u
      c.brake_rate += cfg_.lag_rate * (cfg_.lag_gain * (c.brake_target - c.brake) - c.brake_rate);  // old beta
      c.brake = std::clamp(c.brake + d_brake, 0.0, kMaxBrake);
    } else {
      c.brake = c.brake_target;
    }
    c.throttle = std::clamp(c.throttle_target, 0.0, kMaxThrottle);
    const double acc = kGravity * (c.throttle - c.brake) + 0.01 * (kCoastVel * kCoastVel - c.vel * c.vel);
    c.vel = std::clamp(c.vel + acc / 10.0, 0.0, kMaxVel);
    switch (action) {
      case ACC_UP:
        c.brake_target = 0;
        c.throttle_target = pedal(c.throttle_target, +0.1, kMaxThrottle);
        break;
      case ACC_DOWN:
        c.brake_target = 0;
        c.throttle_target = pedal(c.throttle_target, -0.1, kMaxThrottle);
        break;
      case BRAKE_UP:
        c.throttle_target = 0;
        c.brake_target = pedal(c.brake_target, +0.1, kMaxBrake);
        break;
      case BRAKE_DOWN:
        c.throttle_target = 0;
        c.brake_target = pedal(c.brake_target, -0.1, kMaxBrake);
        break;
      default:
        break;
    }
    return reward;
  }

  // Steps the episode; m_ held.
  tx::StepResult advance(uint32_t action) {
    tx::StepResult r;
    r.reward = transition(car_, action);
    clock_.count(r);  // no terminal state: only the cap ends an episode
    return r;
  }

  void write(const Car& c, double* o) const {
    o[0] = c.target_vel;
    o[1] = c.vel;
    o[2] = cfg_.book_order ? c.brake_target : c.throttle_target;
    o[3] = cfg_.book_order ? c.throttle_target : c.brake_target;
  }

  void refuse_while_running(std::unique_lock<std::mutex>& lock, const char* what) {
    if (running_)
      throw tx::StateError(std::string("vehicle_velocity: ") + what +
                           " while the real-time clock runs; call realtime_stop first");
    join_finished(lock);
  }
  // The clock thread ended on its own (episode over): reap it. m_ held.
  void join_finished(std::unique_lock<std::mutex>& lock) {
    if (!thread_.joinable()) return;
    lock.unlock();
    thread_.join();
    lock.lock();
  }

  void clock_loop() {
    using clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<clock::duration>(
        std::chrono::duration<double, std::milli>(cfg_.period_ms));
    std::unique_lock<std::mutex> lock(m_);
    auto next = clock::now() + period;
    while (!stop_) {
      if (stop_cv_.wait_until(lock, next, [this] { return stop_; })) break;
      const uint32_t action = cfg_.hold_action || fresh_ ? latched_ : static_cast<uint32_t>(NO_OP);
      fresh_ = false;
      last_.result = advance(action);
      last_.action = action;
      write(car_, last_.obs);
      ++tick_;
      const bool ended = clock_.over();
      if (ended) running_ = false;
      tick_cv_.notify_all();
      if (ended) break;
      // Keep to the schedule; deadlines already missed are skipped, not
      // caught up in a burst.
      next += period;
      const auto now = clock::now();
      while (next <= now) next += period;
    }
  }

  Config cfg_;
  uint64_t seed_ = 0;
  tx::Rng rng_;  // the episode's stream (the start state)
  Car car_;
  tx::EpisodeClock clock_;

  // Real-time state, all guarded by m_.
  mutable std::mutex m_;
  std::condition_variable tick_cv_, stop_cv_;
  std::thread thread_;
  bool running_ = false, stop_ = false;
  uint32_t latched_ = NO_OP;
  bool fresh_ = false;
  uint64_t tick_ = 0;
  Tick last_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(VehicleVelocity)
