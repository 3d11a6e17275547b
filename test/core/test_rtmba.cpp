// RTMBA's guarantees (docs/architecture.md, Alg. A.1): stopping always ends
// the model thread; a new model is current before the planner is reset; the
// explorer's [single] episode_end never runs while a planning slice plans.
// Whole trials with real plugins and fixtures loaded through the ABI, and the
// two internal pieces that carry the last two guarantees.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <sched.h>

#include "cpu_pinning.hpp"
#include "planning_gate.hpp"
#include "shared_model.hpp"
#include "texplore/core/config.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"

namespace {

using namespace texplore;

// TSan makes every trial many times slower; a third of the trials keeps the
// test well inside its ctest TIMEOUT there.
#if defined(__SANITIZE_THREAD__)
#define TEXPLORE_TEST_UNDER_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TEXPLORE_TEST_UNDER_TSAN 1
#endif
#endif
#ifdef TEXPLORE_TEST_UNDER_TSAN
constexpr int kStartStopTrials = 1000;
#else
constexpr int kStartStopTrials = 3000;
#endif

// A stop that the model thread's wait could miss hangs join() for good. The
// window is a few instructions wide, so it takes many stops, each at another
// moment of the model thread's loop, to hit: 1-3 steps at 10 kHz, and model
// updates of a random 0-300 us, spread the last update's end around the stop.
// ctest's TIMEOUT turns a hang into a failure.
TEST(Rtmba, RealTimeTrialStartsAndStopsThousandsOfTimes) {
  Runtime::Options o;
  o.extra_paths = {TEXPLORE_CORE_FIXTURE_DIR};
  Runtime rt(o);
  std::vector<Config> configs;
  for (int steps = 1; steps <= 3; ++steps)
    configs.push_back(parse_config(
        "env: two_rooms\n"
        "agent:\n"
        "  model: {name: slow_model, params: {delay_ms: 0, jitter_us: 300}}\n"
        "  planner: {name: value_iteration, params: {max_sweeps: 1}}\n"
        "  explorer: greedy\n"
        "architecture: {type: rtmba, deterministic: false, action_rate_hz: 10000, planning_threads: 1,\n"
        "               planning_slice: 0.0001}\n"
        "experiment: {episodes: 1, max_steps: " + std::to_string(steps) + ", seed: 5}\n",
        "exp.yaml"));
  for (int i = 0; i < kStartStopTrials; ++i) {
    const TrialResult r = run_trial(rt, configs[i % 3], static_cast<uint32_t>(i), nullptr, nullptr);
    ASSERT_FALSE(r.failed) << "trial " << i << ": " << r.error;
    ASSERT_EQ(r.episodes.size(), 1u) << "trial " << i;
  }
}

// episode_end is [single]: the act thread must not call it while a planning
// slice runs value_iteration, which calls the explorer's planning_bonus for
// every state-action it backs up. The fixture explorer fails the trial on
// any overlap; with two planning threads sweeping without pause, a 2 ms
// episode_end that ran beside them would be caught in nearly every episode.
// One real-time trial on Two Rooms at 1000 Hz, value iteration of one sweep
// per plan, with fixtures loadable.
TrialResult real_time_trial(const std::string& model, const std::string& explorer, int planning_threads,
                            const std::string& experiment) {
  Runtime::Options o;
  o.extra_paths = {TEXPLORE_CORE_FIXTURE_DIR};
  Runtime rt(o);
  const Config cfg = parse_config(
      "env: two_rooms\nagent:\n  model: " + model + "\n  planner: {name: value_iteration, params: {max_sweeps: 1}}\n"
      "  explorer: " + explorer + "\narchitecture: {type: rtmba, deterministic: false, action_rate_hz: 1000,\n"
      "               planning_threads: " + std::to_string(planning_threads) + ", planning_slice: 0.001}\n"
      "experiment: " + experiment + "\n",
      "exp.yaml");
  return run_trial(rt, cfg, 0, nullptr, nullptr);
}

// On a loaded machine the planning workers may not wake within a trial's
// 80 ms; the check only means something once planning ran, so trials repeat
// (each one still failing on any overlap) until one had rollouts.
TEST(Rtmba, RealTimeEpisodeEndNeverOverlapsPlanning) {
  uint64_t rollouts = 0;
  for (int seed = 11; seed < 31 && rollouts == 0; ++seed) {
    const TrialResult r = real_time_trial("tabular_model", "{name: overlap_checking_explorer, params: {hold_us: 2000}}",
                                          2, "{episodes: 8, max_steps: 10, seed: " + std::to_string(seed) + "}");
    ASSERT_FALSE(r.failed) << r.error;
    ASSERT_EQ(r.episodes.size(), 8u);
    for (const auto& e : r.episodes) rollouts += e.rollouts;
  }
  EXPECT_GT(rollouts, 0u) << "planning ran in none of 20 trials";
}

// Each real-time episode records how long an experience waited for a model
// trained on it (a 20 ms update: at least that) and the CPU time of the
// act, model and planning threads.
TEST(Rtmba, RealTimeEpisodesRecordTheModelLagAndTheirCpuTime) {
  const TrialResult r = real_time_trial("{name: slow_model, params: {delay_ms: 20, jitter_us: 0}}", "greedy", 1,
                                        "{episodes: 3, max_steps: 40, seed: 3}");
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_EQ(r.episodes.size(), 3u);
  double lag = 0;
  for (const auto& e : r.episodes) {
    lag = std::max(lag, e.model_lag_max_ms);
    EXPECT_GT(e.cpu_time_s, 0) << "episode " << e.episode;
    EXPECT_GT(e.peak_rss_mb, 1.0) << "episode " << e.episode;
  }
  EXPECT_GE(lag, 20.0);
  EXPECT_LT(lag, 60000.0);
}

// architecture.cpus: trials take consecutive CPUs of the process's set, so
// trials run side by side get their own; asking for more than it has fails.
TEST(RtmbaCpus, TrialsTakeConsecutiveCpusOfTheAllowedSet) {
  const std::vector<int> all = detail::allowed_cpus();
  ASSERT_FALSE(all.empty());
  EXPECT_TRUE(detail::trial_cpus(0, 3).empty());
  for (uint32_t t = 0; t < 4; ++t)
    EXPECT_EQ(detail::trial_cpus(1, t), std::vector<int>{all[t % all.size()]}) << "trial " << t;
  EXPECT_EQ(detail::trial_cpus(static_cast<uint32_t>(all.size()), 1).size(), all.size());
  EXPECT_THROW(detail::trial_cpus(static_cast<uint32_t>(all.size()) + 1, 0), std::runtime_error);
}

TEST(RtmbaCpus, APinLastsItsScopeAndGivesTheThreadItsMaskBack) {
  const std::vector<int> all = detail::allowed_cpus();
  const int last = all.back();
  {
    const detail::ScopedThreadPin pin({last});
    EXPECT_EQ(detail::allowed_cpus(), std::vector<int>{last});
    std::thread child([&] { EXPECT_EQ(detail::allowed_cpus(), std::vector<int>{last}) << "threads it starts inherit it"; });
    child.join();
  }
  EXPECT_EQ(detail::allowed_cpus(), all);
}

// A real-time trial confined to one CPU, with the act thread, the model
// thread and two planning threads that never idle, cannot have used more CPU
// time than wall time (unconfined on two idle cores it uses about twice).
TEST(RtmbaCpus, AConfinedTrialUsesAtMostItsCpus) {
  Runtime::Options o;
  o.extra_paths = {TEXPLORE_CORE_FIXTURE_DIR};
  Runtime rt(o);
  const Config cfg = parse_config(
      "env: two_rooms\nagent:\n  model: tabular_model\n  planner: {name: value_iteration, params: {max_sweeps: 1}}\n"
      "  explorer: greedy\narchitecture: {type: rtmba, deterministic: false, action_rate_hz: 1000,\n"
      "               planning_threads: 2, planning_slice: 0.001, cpus: 1}\n"
      "experiment: {episodes: 10, max_steps: 200, seed: 4}\n",
      "exp.yaml");
  const std::vector<int> before = detail::allowed_cpus();
  const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(r.failed) << r.error;
  double cpu = 0, wall = 0;
  for (const auto& e : r.episodes) cpu += e.cpu_time_s, wall += e.wall_time_s;
  EXPECT_GT(wall, 0.2);
  EXPECT_LE(cpu, 1.1 * wall + 0.01) << cpu << " s of CPU in " << wall << " s";
  EXPECT_EQ(detail::allowed_cpus(), before) << "the trial's thread is unpinned afterwards";
}

// Records which model is current each time it is told the model changed.
struct RecordingPlanner {
  const detail::SharedModel<int>& model;
  std::vector<int> current_at_reset;
  void model_changed() { current_at_reset.push_back(*model.get()); }
};

// Alg. A.1 lines 18-19: a slice that starts after UCT-RESET must plan on the
// new model, so the swap comes first. Reset first, the planner would see the
// old model current (1, then 2).
TEST(RtmbaSharedModel, NewModelIsCurrentWhenThePlannerIsReset) {
  detail::SharedModel<int> model(1);
  RecordingPlanner planner{model, {}};
  const std::shared_ptr<const int> held = model.get();
  model.replace(std::make_shared<const int>(2), planner);
  model.replace(std::make_shared<const int>(3), planner);
  EXPECT_EQ(planner.current_at_reset, (std::vector<int>{2, 3}));
  EXPECT_EQ(*model.get(), 3);
  EXPECT_EQ(*held, 1) << "a slice's model outlives its replacement";
}

// The act thread's exclusive call waits for the slice in flight and refuses
// new ones until it is done. No sleeps: the test watches the gate close by
// polling enter(), and the slice it holds open decides when the call may run.
TEST(RtmbaPlanningGate, ExclusiveCallWaitsForSlicesInFlightAndHoldsNewOnesBack) {
  detail::PlanningGate gate;
  ASSERT_TRUE(gate.enter());  // a slice in flight
  std::atomic<bool> slice_done{false}, call_ran{false};
  bool slice_done_in_call = false, refused_in_call = false;
  std::thread act([&] {
    gate.exclusive([&] {
      slice_done_in_call = slice_done.load();
      refused_in_call = !gate.enter();
      call_ran = true;
    });
  });
  while (gate.enter()) gate.leave();  // until the act thread closes the gate
  EXPECT_FALSE(call_ran.load()) << "the call must wait for the slice in flight";
  slice_done = true;
  gate.leave();
  act.join();
  EXPECT_TRUE(call_ran.load());
  EXPECT_TRUE(slice_done_in_call);
  EXPECT_TRUE(refused_in_call) << "no slice may start during the call";
  ASSERT_TRUE(gate.enter()) << "the gate reopens after the call";
  gate.leave();
}

}  // namespace
