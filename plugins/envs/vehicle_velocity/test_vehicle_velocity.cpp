// Vehicle Velocity Control through the real ABI, checked against
// docs/domains/vehicle_velocity.md, including the real-time mode (run under TSan to check races).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>
#include <thread>

#include "../common/env_testing.hpp"
#include "texplore/conformance.hpp"

TEXPLORE_ENV_CONFORMANCE(VehicleVelocityConformance, "vehicle_velocity", "{}");
TEXPLORE_ENV_CONFORMANCE(VehicleVelocityCodeConformance, "vehicle_velocity",
                         "{brake_lag: false, feature_order: code, pedal_step: code, seeds: code, "
                         "targets: 2to7}");

namespace {

using txenv_test::Env;
constexpr uint32_t NOOP = 0, ACC_UP = 1, ACC_DOWN = 2, BRAKE_UP = 3, BRAKE_DOWN = 4;
// Book feature order.
constexpr int DES = 0, CUR = 1, BRK = 2, ACC = 3;

// An independent model of the step in docs/domains/vehicle_velocity.md
// (round-to-0.1 pedals).
struct Sim {
  double vstar, v, T, B, theta, beta = 0, u = 0;
  bool lag;
  double lag_rate = 0.3, lag_gain = 3.0;  // 0.7 u + 0.9 (B - beta) by default
  double step(uint32_t a) {
    const double r = -10 * std::fabs(v - vstar);
    if (lag) {
      const double db = u / 10;
      u = (1 - lag_rate) * u + lag_rate * lag_gain * (B - beta);
      beta = std::min(1.0, std::max(0.0, beta + db));
    } else {
      beta = B;
    }
    theta = std::min(0.4, std::max(0.0, T));
    const double alpha = 9.81 * (theta - beta) + 0.01 * (3.1 * 3.1 - v * v);
    v = std::min(12.0, std::max(0.0, v + alpha / 10));
    auto q = [](double x, double hi) { return std::round(std::min(hi, std::max(0.0, x)) * 10) / 10; };
    if (a == ACC_UP) B = 0, T = q(T + 0.1, 0.4);
    if (a == ACC_DOWN) B = 0, T = q(T - 0.1, 0.4);
    if (a == BRAKE_UP) T = 0, B = q(B + 0.1, 1.0);
    if (a == BRAKE_DOWN) T = 0, B = q(B - 0.1, 1.0);
    return r;
  }
};

Sim sim_from(const std::vector<double>& obs, bool lag) {
  Sim s{obs[DES], obs[CUR], obs[ACC], obs[BRK], obs[ACC], 0, 0, lag};
  return s;
}

TEST(VehicleVelocity, SpecMatchesDomainsMd) {
  Env env("vehicle_velocity");
  const tx::EnvSpec& s = env.spec;
  EXPECT_EQ(s.name, "vehicle_velocity");
  ASSERT_EQ(s.num_features(), 4u);
  const char* names[] = {"DES-VEL", "CURR-VEL", "BRAKE", "ACCELERATOR"};
  const double hi[] = {12, 12, 1.0, 0.4};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s.features[i].name, names[i]);
    EXPECT_EQ(s.features[i].min, 0);
    EXPECT_EQ(s.features[i].max, hi[i]);
    EXPECT_FALSE(s.features[i].is_integer);
  }
  EXPECT_EQ(s.actions, (std::vector<std::string>{"NO-OP", "ACC-UP", "ACC-DOWN", "BRAKE-UP", "BRAKE-DOWN"}));
  EXPECT_EQ(s.reward_min, -120);
  EXPECT_EQ(s.reward_max, 0);
  EXPECT_EQ(s.discount, 0.95);
  EXPECT_TRUE(s.episodic);
  EXPECT_EQ(s.max_steps, 100u);
  EXPECT_EQ(s.action_rate_hz, 10);
  EXPECT_TRUE(s.has_realtime);
  const tx::EnvSpec code = Env("vehicle_velocity", "{feature_order: code}").spec;
  EXPECT_EQ(code.features[2].name, "ACCELERATOR");
  EXPECT_EQ(code.features[3].name, "BRAKE");
  EXPECT_EQ(Env("vehicle_velocity", "{realtime_period_ms: 5}").spec.action_rate_hz, 200);
}

TEST(VehicleVelocity, RewardIsMinusTenTimesTheVelocityError) {
  Env env("vehicle_velocity");
  tx::Rng rng(3);
  for (uint64_t ep = 0; ep < 20; ++ep) {
    std::vector<double> before = env.reset(ep);
    for (int t = 0; t < 100; ++t) {
      const tx::StepResult r = env.step(rng.index(5));
      EXPECT_EQ(r.reward, -10.0 * std::fabs(before[CUR] - before[DES]));
      before = env.obs;
    }
  }
}

TEST(VehicleVelocity, DynamicsMatchTheEquations) {
  for (const bool lag : {true, false}) {
    Env env("vehicle_velocity", lag ? "{}" : "{brake_lag: false}");
    tx::Rng rng(8);
    for (uint64_t ep = 0; ep < 30; ++ep) {
      Sim sim = sim_from(env.reset(ep), lag);
      for (int t = 0; t < 100; ++t) {
        // Bias towards braking so the lag matters.
        const uint32_t a = rng.bernoulli(0.3) ? BRAKE_UP : rng.index(5);
        const double r = sim.step(a);
        const tx::StepResult got = env.step(a);
        ASSERT_NEAR(got.reward, r, 1e-9) << "lag " << lag << " ep " << ep << " t " << t;
        ASSERT_NEAR(env.obs[CUR], sim.v, 1e-12) << "lag " << lag << " ep " << ep << " t " << t;
        ASSERT_EQ(env.obs[DES], sim.vstar);
        ASSERT_EQ(env.obs[ACC], sim.T);
        ASSERT_EQ(env.obs[BRK], sim.B);
      }
    }
  }
}

TEST(VehicleVelocity, BrakeLagStepResponse) {
  // The model's response to a 0 -> 1 and a 0 -> 0.5 target (docs/domains/
  // vehicle_velocity.md, verified on the code): slow to start, fast, then slow.
  Sim s{0, 0, 0, 1.0, 0, 0, 0, true};
  const double expected[] = {0, 0.09, 0.24, 0.43, 0.63, 0.82, 0.99, 1.0};
  for (double e : expected) {
    s.step(NOOP);
    EXPECT_NEAR(s.beta, e, 0.006);
  }
  Sim h{0, 0, 0, 0.5, 0, 0, 0, true};
  double peak = 0;
  int peak_step = 0;
  for (int t = 1; t <= 40; ++t) {
    h.step(NOOP);
    if (h.beta > peak) peak = h.beta, peak_step = t;
    if (t == 25) {
      EXPECT_NEAR(h.beta, 0.5, 0.03);
    }
  }
  EXPECT_NEAR(peak, 0.645, 0.005);
  EXPECT_NEAR(peak_step, 11, 1);
  // The plugin's brake: infer beta from the velocity change while the car
  // moves (v in (0, 12)): 10 dv = 9.81 (theta - beta) + 0.01 (3.1^2 - v^2).
  for (const bool lag : {true, false}) {
    Env env("vehicle_velocity", std::string("{targets: 7to2") + (lag ? "}" : ", brake_lag: false}"));
    Sim sim = sim_from(env.reset(4), lag);
    double theta = env.obs[ACC], prev_b = 0;
    for (int t = 0; t < 6; ++t) {
      const double v0 = env.obs[CUR];
      sim.step(BRAKE_UP);
      env.step(BRAKE_UP);
      const double v1 = env.obs[CUR];
      ASSERT_GT(v1, 0);
      const double beta = theta - (10 * (v1 - v0) - 0.01 * (3.1 * 3.1 - v0 * v0)) / 9.81;
      EXPECT_NEAR(beta, sim.beta, 1e-9) << t;
      if (!lag) {
        EXPECT_NEAR(beta, prev_b, 1e-9) << "no lag: the brake reaches its target at once";
      } else if (t >= 1) {
        EXPECT_LT(beta, prev_b - 1e-6) << "lag: the brake trails its target";
      }
      prev_b = env.obs[BRK];
      theta = 0;  // BRAKE-UP released the throttle
    }
  }
}

TEST(VehicleVelocity, ActionsMoveThePedalTargets) {
  Env env("vehicle_velocity", "{targets: 2to5}");
  env.reset(1);
  for (int i = 0; i < 5; ++i) env.step(ACC_DOWN);
  EXPECT_EQ(env.obs[ACC], 0);
  EXPECT_EQ(env.obs[BRK], 0);
  const double up[] = {0.1, 0.2, 0.3, 0.4, 0.4};
  for (double e : up) {
    env.step(ACC_UP);
    EXPECT_EQ(env.obs[ACC], e);
  }
  env.step(BRAKE_UP);  // releases the throttle
  EXPECT_EQ(env.obs[ACC], 0);
  EXPECT_EQ(env.obs[BRK], 0.1);
  for (int i = 0; i < 12; ++i) env.step(BRAKE_UP);
  EXPECT_EQ(env.obs[BRK], 1.0);
  const double down[] = {0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0, 0};
  for (double e : down) {
    env.step(BRAKE_DOWN);
    EXPECT_EQ(env.obs[BRK], e);  // exact tenths when rounding
  }
  env.step(BRAKE_UP);
  env.step(ACC_UP);  // releases the brake
  EXPECT_EQ(env.obs[BRK], 0);
  EXPECT_EQ(env.obs[ACC], 0.1);
  env.step(NOOP);
  EXPECT_EQ(env.obs[ACC], 0.1);
}

TEST(VehicleVelocity, CodePedalTruncationQuirk) {
  Env env("vehicle_velocity", "{pedal_step: code, targets: 2to5}");
  env.reset(1);
  for (int i = 0; i < 10; ++i) env.step(BRAKE_UP);
  EXPECT_EQ(env.obs[BRK], 1.0);
  env.step(BRAKE_DOWN);
  EXPECT_NEAR(env.obs[BRK], 0.8, 1e-6);  // not 0.9
  env.step(BRAKE_DOWN);
  EXPECT_NEAR(env.obs[BRK], 0.6, 1e-6);  // not 0.7
  env.step(BRAKE_DOWN);
  EXPECT_NEAR(env.obs[BRK], 0.5, 1e-6);
}

TEST(VehicleVelocity, EpisodesAreExactlyOneHundredSteps) {
  Env env("vehicle_velocity");
  for (uint64_t ep = 0; ep < 3; ++ep) {
    env.reset(ep);
    for (int t = 1; t < 100; ++t) {
      const tx::StepResult r = env.step(static_cast<uint32_t>(t % 5));
      ASSERT_FALSE(r.terminated);
      ASSERT_FALSE(r.truncated) << t;
    }
    const tx::StepResult r = env.step(0);
    EXPECT_TRUE(r.truncated);
    EXPECT_FALSE(r.terminated);
    EXPECT_THROW(env.step(0), tx::Error);
  }
}

TEST(VehicleVelocity, StartStates) {
  Env env("vehicle_velocity");
  std::set<double> des, cur, acc;
  for (uint64_t i = 0; i < 3000; ++i) {
    env.reset(i);
    des.insert(env.obs[DES]);
    cur.insert(env.obs[CUR]);
    acc.insert(env.obs[ACC]);
    EXPECT_EQ(env.obs[BRK], 0);
  }
  std::set<double> zero_to_eleven;
  for (int k = 0; k <= 11; ++k) zero_to_eleven.insert(k);
  EXPECT_EQ(des, zero_to_eleven);
  EXPECT_EQ(cur, zero_to_eleven);
  EXPECT_EQ(acc, (std::set<double>{0, 0.1, 0.2, 0.3, 0.4}));
  const std::pair<const char*, std::pair<double, double>> pairs[] = {
      {"2to5", {5, 2}}, {"2to7", {7, 2}}, {"7to2", {2, 7}}};
  for (const auto& [name, vv] : pairs) {
    Env e("vehicle_velocity", std::string("{targets: ") + name + "}");
    e.reset(5);
    EXPECT_EQ(e.obs[DES], vv.first) << name;
    EXPECT_EQ(e.obs[CUR], vv.second) << name;
  }
}

TEST(VehicleVelocity, CoastsToThreePointOne) {
  Env env("vehicle_velocity", "{targets: 7to2, max_steps: 0}");
  env.reset(2);
  for (int i = 0; i < 4; ++i) env.step(ACC_DOWN);
  for (int i = 0; i < 3000; ++i) env.step(NOOP);  // time constant ~160 steps
  EXPECT_NEAR(env.obs[CUR], 3.1, 0.01);
}

TEST(VehicleVelocity, Seeds) {
  EXPECT_TRUE(Env("vehicle_velocity").seeds().empty());
  EXPECT_TRUE(Env("vehicle_velocity", "{seeds: none}").seeds().empty());
  Env env("vehicle_velocity", "{seeds: code, targets: 2to7}");
  const auto seeds = env.seeds();
  ASSERT_EQ(seeds.size(), 25u);
  for (uint32_t i = 0; i < 25; ++i) {
    const tx::Experience& e = seeds[i];
    EXPECT_EQ(e.action, i % 5);
    EXPECT_EQ(e.state[DES], 7);
    EXPECT_GE(e.state[CUR], 0);
    EXPECT_LT(e.state[CUR], 11);
    EXPECT_TRUE(e.state[ACC] == 0 || e.state[BRK] == 0);
    EXPECT_LE(e.state[BRK], 0.9);
    EXPECT_EQ(e.reward, -10 * std::fabs(e.state[CUR] - 7));
    EXPECT_FALSE(e.terminal);
    // True pedals start at their targets and u = 0, so with lag the brake
    // holds: the model of the test reproduces the next state.
    Sim s{e.state[DES], e.state[CUR], e.state[ACC], e.state[BRK], e.state[ACC], e.state[BRK], 0, true};
    s.step(e.action);
    EXPECT_NEAR(e.next_state[CUR], s.v, 1e-12);
    EXPECT_EQ(e.next_state[ACC], s.T);
    EXPECT_EQ(e.next_state[BRK], s.B);
  }
}

TEST(VehicleVelocity, CopyContinuesIdentically) {
  Env env("vehicle_velocity");
  env.reset(6);
  for (int t = 0; t < 20; ++t) env.step(BRAKE_UP);  // the hidden brake state is in motion
  tx::Object copy = env.obj;
  tx::EnvRef c(copy);
  std::vector<double> obs(4);
  for (int t = 0; t < 80; ++t) {
    const uint32_t a = static_cast<uint32_t>((t * 3) % 5);
    const tx::StepResult r1 = env.step(a), r2 = c.step(a, obs.data());
    ASSERT_EQ(env.obs, obs) << t;
    ASSERT_EQ(r1.reward, r2.reward);
    ASSERT_EQ(r1.truncated, r2.truncated);
  }
}

// A fixed task and a different brake actuator, without recompiling: the
// plugin's brake (inferred from the velocity) follows the model's lag with
// the same rate and gain.
TEST(VehicleVelocity, VelocitiesAndBrakeLagAreParameters) {
  Env fixed("vehicle_velocity", "{velocities: [3, 9]}");
  for (uint64_t seed : {1, 2, 3}) {
    fixed.reset(seed);
    EXPECT_EQ(fixed.obs[CUR], 3);
    EXPECT_EQ(fixed.obs[DES], 9);
  }
  Env env("vehicle_velocity", "{velocities: [9, 2], brake_lag_rate: 0.1, brake_lag_gain: 5}");
  Sim sim = sim_from(env.reset(4), true);
  sim.lag_rate = 0.1;
  sim.lag_gain = 5;
  Sim book = sim;
  book.lag_rate = 0.3;
  book.lag_gain = 3;
  double theta = env.obs[ACC];
  for (int t = 0; t < 6; ++t) {
    const double v0 = env.obs[CUR];
    sim.step(BRAKE_UP);
    book.step(BRAKE_UP);
    env.step(BRAKE_UP);
    const double v1 = env.obs[CUR];
    ASSERT_GT(v1, 0);
    const double beta = theta - (10 * (v1 - v0) - 0.01 * (3.1 * 3.1 - v0 * v0)) / 9.81;
    EXPECT_NEAR(beta, sim.beta, 1e-9) << t;
    if (t >= 3) {
      EXPECT_LT(beta, book.beta - 1e-3) << "the slower actuator trails the book's";
    }
    theta = 0;
  }
  txenv_test::expect_refused("vehicle_velocity", "{velocities: [3]}", "expected [start CURR-VEL, DES-VEL]");
  txenv_test::expect_refused("vehicle_velocity", "{velocities: [13, 2]}", "[0, 12]");
  txenv_test::expect_refused("vehicle_velocity", "{targets: 2to5, velocities: [1, 2]}", "'2to5' conflicts with velocities");
  txenv_test::expect_refused("vehicle_velocity", "{brake_lag_rate: 2}", "brake_lag_rate");
}

TEST(VehicleVelocity, BadParametersAreRefused) {
  txenv_test::expect_refused("vehicle_velocity", "{targets: 3to9}", "targets");
  txenv_test::expect_refused("vehicle_velocity", "{realtime_period_ms: 0}", "realtime_period_ms");
  txenv_test::expect_refused("vehicle_velocity", "{realtime_hold: nothing}", "realtime_hold");
  txenv_test::expect_refused("vehicle_velocity", "{pedal_step: floor}", "pedal_step");
  txenv_test::expect_refused("vehicle_velocity", "{feature_order: random}", "feature_order");
  txenv_test::expect_refused("vehicle_velocity", "{brake_lag: 2}", "brake_lag");
}

// ---------------------------------------------------------------- real time --

constexpr uint64_t kWait = 5ull * 1000 * 1000 * 1000;  // generous: never expected to expire

struct Ticker {
  explicit Ticker(tx::EnvRef ref) : e(ref) {}
  tx::EnvRef e;
  uint64_t tick = 0;
  std::vector<double> obs = std::vector<double>(4);
  tx::StepResult r;
  uint32_t applied = 99;
  bool next() {
    const uint64_t before = tick;
    const bool ok = e.realtime_wait(kWait, tick, obs.data(), r, applied);
    if (ok) {
      EXPECT_GT(tick, before);
    }
    return ok;
  }
};

TEST(VehicleVelocityRealtime, HoldsTheLastActionWhenNoneIsSubmitted) {
  Env env("vehicle_velocity", "{realtime_period_ms: 5, targets: 2to5, max_steps: 0}");
  env.reset(1);
  const double t0 = env.obs[ACC];
  env.ref.realtime_start();
  Ticker t(env.ref);
  // Before any submission the world applies NO-OP.
  ASSERT_TRUE(t.next());
  EXPECT_EQ(t.applied, NOOP);
  EXPECT_EQ(t.obs[ACC], t0);
  env.ref.realtime_submit(BRAKE_UP);
  int seen_brake = 0;
  uint64_t first_brake_tick = 0;
  while (seen_brake < 20) {
    ASSERT_TRUE(t.next());
    if (t.applied == BRAKE_UP && first_brake_tick == 0) first_brake_tick = t.tick;
    if (first_brake_tick) {
      EXPECT_EQ(t.applied, BRAKE_UP) << "tick " << t.tick << ": the last action was not held";
      ++seen_brake;
    } else {
      EXPECT_EQ(t.applied, NOOP);
    }
  }
  // Held BRAKE-UP for at least 20 ticks: the brake target is at its maximum.
  EXPECT_EQ(t.obs[BRK], 1.0);
  EXPECT_EQ(t.obs[ACC], 0);
  env.ref.realtime_submit(ACC_UP);
  do ASSERT_TRUE(t.next());
  while (t.applied != ACC_UP);
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(t.next());
    EXPECT_EQ(t.applied, ACC_UP);
  }
  EXPECT_EQ(t.obs[ACC], 0.4);
  EXPECT_EQ(t.obs[BRK], 0);
  env.ref.realtime_stop();
}

TEST(VehicleVelocityRealtime, PedalsHoldAppliesNoOpWithoutAFreshAction) {
  Env env("vehicle_velocity", "{realtime_period_ms: 5, targets: 2to5, max_steps: 0, realtime_hold: pedals}");
  env.reset(1);
  env.ref.realtime_start();
  Ticker t(env.ref);
  ASSERT_TRUE(t.next());
  env.ref.realtime_submit(BRAKE_UP);
  // Wait for its effect (a loaded machine may hide the tick that applied it).
  for (int i = 0; i < 1000 && t.obs[BRK] != 0.1; ++i) ASSERT_TRUE(t.next());
  ASSERT_EQ(t.obs[BRK], 0.1);
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(t.next());
    EXPECT_EQ(t.applied, NOOP);
  }
  EXPECT_EQ(t.obs[BRK], 0.1);  // the pedal target was held
  env.ref.realtime_stop();
}

TEST(VehicleVelocityRealtime, TicksFollowTheStepDynamics) {
  // Record every tick; replay the applied actions with step() from the same
  // reset: identical observations and rewards.
  const std::string yaml = "{realtime_period_ms: 10, max_steps: 30}";
  Env env("vehicle_velocity", yaml);
  const std::vector<double> start = env.reset(21);
  env.ref.realtime_start();
  Ticker t(env.ref);
  std::vector<uint32_t> applied;
  std::vector<std::vector<double>> observations;
  std::vector<double> rewards;
  bool gap = false, truncated = false;
  uint64_t last_tick = 0;
  while (!truncated) {
    env.ref.realtime_submit(static_cast<uint32_t>(applied.size() % 5));
    ASSERT_TRUE(t.next());
    gap = gap || t.tick != last_tick + 1;
    last_tick = t.tick;
    applied.push_back(t.applied);
    observations.push_back(t.obs);
    rewards.push_back(t.r.reward);
    truncated = t.r.truncated;
    EXPECT_FALSE(t.r.terminated);
  }
  EXPECT_EQ(last_tick, 30u) << "the episode ends on its 30th tick";
  // The clock stopped by itself: no further tick, and waiting returns at once.
  EXPECT_FALSE(t.next());
  EXPECT_EQ(t.tick, 30u);
  env.ref.realtime_stop();
  EXPECT_THROW(env.step(0), tx::Error);  // the episode is over
  if (gap) GTEST_SKIP() << "the waiter missed a tick (machine too loaded); replay skipped";
  Env replay("vehicle_velocity", yaml);
  ASSERT_EQ(replay.reset(21), start);
  for (size_t i = 0; i < applied.size(); ++i) {
    const tx::StepResult r = replay.step(applied[i]);
    EXPECT_EQ(replay.obs, observations[i]) << "tick " << i + 1;
    EXPECT_EQ(r.reward, rewards[i]) << "tick " << i + 1;
  }
}

TEST(VehicleVelocityRealtime, StepAndResetRefusedWhileRunningThenUsableAfterStop) {
  Env env("vehicle_velocity", "{realtime_period_ms: 5, max_steps: 0}");
  env.reset(3);
  env.ref.realtime_start();
  EXPECT_THROW(env.ref.realtime_start(), tx::Error);
  try {
    env.step(0);
    ADD_FAILURE() << "step accepted while the clock runs";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_STATE);
  }
  EXPECT_THROW(env.reset(4), tx::Error);
  Ticker t(env.ref);
  ASSERT_TRUE(t.next());
  ASSERT_TRUE(t.next());
  // A copy of a running env is an ordinary, stopped env.
  tx::Object copy = env.obj;
  std::vector<double> obs(4);
  tx::EnvRef(copy).step(0, obs.data());
  env.ref.realtime_stop();
  env.ref.realtime_stop();  // idempotent
  // After the stop: asking for any tick gives the last one; nothing newer
  // comes, and waiting for it returns at once.
  uint64_t latest = 0;
  ASSERT_TRUE(env.ref.realtime_wait(0, latest, obs.data(), t.r, t.applied));
  EXPECT_GE(latest, t.tick);
  EXPECT_FALSE(env.ref.realtime_wait(kWait, latest, obs.data(), t.r, t.applied));
  // Stepping continues from where the clock stopped (NO-OP keeps the targets).
  const std::vector<double> where = obs;
  env.step(NOOP);
  EXPECT_EQ(env.obs[DES], where[DES]);
  EXPECT_EQ(env.obs[BRK], where[BRK]);
  EXPECT_EQ(env.obs[ACC], where[ACC]);
  // Restart after a reset; tick numbers keep growing.
  env.reset(5);
  env.ref.realtime_start();
  ASSERT_TRUE(t.next());
  EXPECT_GT(t.tick, latest);
  env.ref.realtime_stop();
}

TEST(VehicleVelocityRealtime, ConcurrentSubmitsAndDestructionWhileRunning) {
  for (int rep = 0; rep < 3; ++rep) {
    Env env("vehicle_velocity", "{realtime_period_ms: 2, max_steps: 0}");
    env.reset(static_cast<uint64_t>(rep));
    env.ref.realtime_start();
    std::atomic<bool> done{false};
    std::vector<std::thread> submitters;
    for (int k = 0; k < 3; ++k)
      submitters.emplace_back([&, k] {
        uint32_t a = static_cast<uint32_t>(k);
        while (!done.load()) {
          env.ref.realtime_submit(a);
          a = (a + 1) % 5;
          std::this_thread::yield();
        }
      });
    Ticker t(env.ref);
    for (int i = 0; i < 15; ++i) {
      ASSERT_TRUE(t.next());
      EXPECT_LT(t.applied, 5u);
    }
    done = true;
    for (auto& th : submitters) th.join();
    // No realtime_stop: destroying the env must stop and join its clock.
  }
}

}  // namespace
