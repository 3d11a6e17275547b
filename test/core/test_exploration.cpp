// The host side of the targeted-exploration extensions (abi.h): every new
// explorer runs in the sequential architecture and in RTMBA, deterministic
// runs repeating bit for bit per seed; the composition refuses an explorer
// whose needs the model cannot meet with one line naming the YAML place (as
// `texplore check` does); the model views plan on one member, or on every
// member as its own actions merged by max (Eq. 10); objectives get planners
// of their own; the presets compose; LEO's resolved configuration reads back.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "exploration_planning.hpp"
#include "texplore/core/config.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"

namespace fs = std::filesystem;

namespace {

using namespace texplore;

// A small TEXPLORE agent, quick enough to run a few episodes in a test.
std::string agent_config(const std::string& explorer, const std::string& architecture,
                         const std::string& model = "") {
  const std::string m =
      model.empty()
          ? "{name: texplore_model, params: {learner: {name: random_forest, params: {trees: 3}}}}"
          : model;
  return "env: {name: two_rooms, params: {stochastic: true}}\n"
         "agent:\n"
         "  model: " + m + "\n"
         "  planner: {name: uct_planner, params: {max_depth: 8}}\n"
         "  explorer: " + explorer + "\n"
         "architecture: " + architecture + "\n"
         "experiment: {episodes: 2, max_steps: 25, seed: 11}\n";
}

struct Summary {
  std::vector<double> returns;
  std::vector<uint32_t> steps;
  std::vector<uint64_t> rollouts;
  bool operator==(const Summary& o) const {
    return returns == o.returns && steps == o.steps && rollouts == o.rollouts;
  }
};

Summary summary(const TrialResult& r) {
  Summary s;
  for (const auto& e : r.episodes) {
    s.returns.push_back(e.episode_return);
    s.steps.push_back(e.steps);
    s.rollouts.push_back(e.rollouts);
  }
  return s;
}

const std::vector<std::string>& new_explorers() {
  static const std::vector<std::string> all = {
      "boltzmann",
      "{name: variance_bonus, params: {v: 10}}",
      "{name: vanir, params: {v: 1, n: 5, u: 1}}",
      "{name: vanir, params: {v: 5, n: 5, task_reward: replace}}",
      "{name: texplore_ee, params: {v_min: -5}}",
      "bayesian_dp_like",
      "boss_like",
      // The full Bayesian methods (book Sec. 5.1.1): explorer|model.
      "bayesian_dp_like|{name: dirichlet_model, params: {members: 4}}",
      "boss_like|{name: dirichlet_model, params: {members: 3, resample_visits: 3}}",
      "{name: leo, params: {strategies: [greedy, vanir_novelty_only, max:COL], feature_strategies: false}}",
      "{name: region_curiosity, params: {task_reward: replace}}",
      "{name: region_curiosity, params: {reward: prediction_error}}|{name: tabular_model, params: {optimistic: false, self_transitions: true}}",
      "{name: vanir, params: {v: 0, n: 0, u: 10, m: 2, unvisited_ends: true, task_reward: replace}}",
      "{name: phased, params: {explore: {name: region_curiosity, params: {task_reward: replace}}}}",
  };
  return all;
}

class EveryExplorer : public ::testing::TestWithParam<std::string> {};

// The agent of a parameter "explorer" or "explorer|model".
std::string agent_config_of(const std::string& param, const std::string& architecture) {
  const size_t bar = param.find('|');
  if (bar == std::string::npos) return agent_config(param, architecture);
  return agent_config(param.substr(0, bar), architecture, param.substr(bar + 1));
}

TEST_P(EveryExplorer, SequentialDeterministicRepeatsBitForBit) {
  const Config cfg =
      parse_config(agent_config_of(GetParam(), "{type: sequential, deterministic: true, rollouts_per_step: 10}"),
                   "exp.yaml");
  Runtime rt1, rt2;
  const TrialResult a = run_trial(rt1, cfg, 0, nullptr, nullptr);
  const TrialResult b = run_trial(rt2, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(a.failed) << a.error;
  ASSERT_FALSE(b.failed) << b.error;
  ASSERT_EQ(a.episodes.size(), 2u);
  EXPECT_TRUE(summary(a) == summary(b));
  EXPECT_GT(a.episodes[0].rollouts, 0u);
}

TEST_P(EveryExplorer, RtmbaDeterministicRepeatsBitForBit) {
  const Config cfg =
      parse_config(agent_config_of(GetParam(), "{type: rtmba, deterministic: true, rollouts_per_step: 10}"), "exp.yaml");
  Runtime rt;
  const TrialResult a = run_trial(rt, cfg, 0, nullptr, nullptr);
  const TrialResult b = run_trial(rt, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(a.failed) << a.error;
  ASSERT_EQ(a.episodes.size(), 2u);
  EXPECT_TRUE(summary(a) == summary(b));
  const TrialResult c = run_trial(rt, cfg, 1, nullptr, nullptr);
  ASSERT_FALSE(c.failed) << c.error;
}

TEST_P(EveryExplorer, RtmbaRealTimeRuns) {
  const Config cfg = parse_config(
      agent_config_of(GetParam(), "{type: rtmba, deterministic: false, action_rate_hz: 200, planning_threads: 2}"),
      "exp.yaml");
  Runtime rt;
  const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_EQ(r.episodes.size(), 2u);
  for (const auto& e : r.episodes) EXPECT_GT(e.steps, 0u);
}

INSTANTIATE_TEST_SUITE_P(Explorers, EveryExplorer, ::testing::ValuesIn(new_explorers()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return "e" + std::to_string(info.index);
                         });

// --- refusals at composition (what `texplore check` runs) ---------------------

std::string refusal(const std::string& text, Runtime* rt = nullptr) {
  Runtime own;
  Runtime& r = rt ? *rt : own;
  try {
    const Config cfg = parse_config(text, "exp.yaml");
    load_config_plugins(r, cfg);
    compose(r, cfg, 1);
  } catch (const tx::Error& e) {
    return e.what();
  }
  return "";
}

void expect_one_line_with(const std::string& what, const std::vector<std::string>& parts) {
  ASSERT_FALSE(what.empty()) << "accepted";
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "no '" << p << "' in: " << what;
}

const char* kSeq = "{type: sequential}";

TEST(ExplorationChecks, StatisticTheModelDoesNotReportRefused) {
  expect_one_line_with(refusal(agent_config("{name: variance_bonus, params: {v: 1}}", kSeq, "tabular_model")),
                       {"exp.yaml:5:", "agent.explorer", "variance_bonus", "disagreement", "tabular_model",
                        "does not report", "reports: visits"});
  // A single tree per feature has nothing to disagree about; its novelty is fine.
  const std::string single = "{name: texplore_model, params: {learner: c45_tree}}";
  expect_one_line_with(refusal(agent_config("{name: vanir, params: {v: 1, n: 5}}", kSeq, single)),
                       {"exp.yaml:5:", "vanir", "disagreement", "texplore_model"});
  EXPECT_EQ(refusal(agent_config("{name: vanir, params: {v: 0, n: 5}}", kSeq, single)), "");
  EXPECT_EQ(refusal(agent_config("{name: variance_bonus, params: {v: 0}}", kSeq, "tabular_model")), "");
  // A LEO strategy's needs are LEO's.
  expect_one_line_with(
      refusal(agent_config("{name: leo, params: {strategies: [greedy, vanir_variance_only]}}", kSeq, "tabular_model")),
      {"agent.explorer", "leo", "disagreement", "tabular_model"});
}

TEST(ExplorationChecks, ModelViewWithoutMembersRefused) {
  for (const char* e : {"bayesian_dp_like", "boss_like"})
    expect_one_line_with(refusal(agent_config(e, kSeq, "tabular_model")),
                         {"exp.yaml:5:", "agent.explorer", e, "tabular_model", "has no members"});
}

// Issue 11's bad input: a Dirichlet prior is over a discretized domain, so
// a continuous feature without bins is refused at check time, at its place.
TEST(ExplorationChecks, DirichletPriorOnAContinuousEnvWithoutBinsRefused) {
  const std::string text =
      "env: mountain_car\n"
      "agent:\n"
      "  model: dirichlet_model\n"
      "  planner: uct_planner\n"
      "  explorer: boss_like\n";
  expect_one_line_with(refusal(text), {"exp.yaml:3", "nbins", "continuous feature", "discretized"});
  EXPECT_EQ(refusal("env: mountain_car\nagent:\n  model: {name: dirichlet_model, params: {nbins: [20]}}\n"
                    "  planner: uct_planner\n  explorer: boss_like\n"),
            "");
}

TEST(ExplorationChecks, BadExplorerParametersRefusedNamingTheirPlace) {
  expect_one_line_with(refusal(agent_config("{name: vanir, params: {v: 0, n: 0, task_reward: replace}}", kSeq)),
                       {"exp.yaml:5:", "agent.explorer.params.task_reward", "nothing to plan on"});
  expect_one_line_with(refusal(agent_config("{name: texplore_ee, params: {explore_reward: 1}}", kSeq)),
                       {"agent.explorer", "v_min", "missing required"});
  expect_one_line_with(refusal(agent_config("{name: leo, params: {strategies: [greedy, no_such_thing]}}", kSeq)),
                       {"exp.yaml:5:", "agent.explorer.params.strategies[1]", "unknown strategy 'no_such_thing'"});
}

// --- the host's model views and objectives --------------------------------------

Runtime::Options with_fixtures() {
  Runtime::Options o;
  o.extra_paths = {TEXPLORE_CORE_FIXTURE_DIR};
  return o;
}

TEST(ExplorationChecks, PlannerThatDoesNotApplyPlanningRewardsRefused) {
  Runtime rt(with_fixtures());
  const std::string text = "env: two_rooms\n"
                           "agent:\n"
                           "  model: texplore_model\n"
                           "  planner: bonus_only_planner\n"
                           "  explorer: ";
  for (const char* e : {"{name: vanir, params: {task_reward: replace}}", "{name: texplore_ee, params: {v_min: 0}}"})
    expect_one_line_with(refusal(text + e + "\n", &rt),
                         {"exp.yaml:4:", "agent.planner", "bonus_only_planner", "does not apply an explorer's planning "
                                                                                "reward"});
  EXPECT_EQ(refusal(text + "greedy\n", &rt), "");
  EXPECT_EQ(refusal(text + "bayesian_dp_like\n", &rt), "") << "a model view needs no planning reward";
}

// TX_EXPLORER_EXT_PREDICTION_ERROR: the host tells the explorer the
// model's error on each experience before the model learns it (the fixture
// checks 1 before a state-action is learned, 0 after, on a deterministic
// env), in the sequential architecture and in deterministic RTMBA; and
// refuses it at check time with a model that cannot measure it.
TEST(ExplorationErrors, TheModelsErrorOnEachExperienceComesBeforeItLearns) {
  for (const char* arch : {"{type: sequential, deterministic: true, rollouts_per_step: 5}",
                           "{type: rtmba, deterministic: true, rollouts_per_step: 5}"}) {
    Runtime rt(with_fixtures());
    const std::string text = "env: {name: two_rooms, params: {stochastic: false}}\n"
                             "agent:\n"
                             "  model: {name: tabular_model, params: {optimistic: false, nbins: [0]}}\n"
                             "  planner: {name: uct_planner, params: {max_depth: 4}}\n"
                             "  explorer: error_checking_explorer\n"
                             "architecture: " + std::string(arch) + "\n"
                             "experiment: {episodes: 3, max_steps: 40, seed: 4, seed_experiences: false}\n";
    const TrialResult r = run_trial(rt, parse_config(text, "exp.yaml"), 0, nullptr, nullptr);
    ASSERT_FALSE(r.failed) << arch << ": " << r.error;
    ASSERT_EQ(r.episodes.size(), 3u) << arch;
  }
}

TEST(ExplorationChecks, PredictionErrorWithAModelThatCannotMeasureItRefused) {
  // members_model (a test fixture) offers neither next-state probabilities
  // nor a distribution.
  Runtime rt(with_fixtures());
  const std::string head = "env: two_rooms\nagent:\n  model: members_model\n  planner: uct_planner\n  explorer: ";
  expect_one_line_with(refusal(head + "{name: region_curiosity, params: {reward: prediction_error}}\n", &rt),
                       {"exp.yaml:5:", "agent.explorer", "region_curiosity", "prediction error", "members_model",
                        "next-state probabilities"});
  // Through a phase: wanted, so refused the same way; with no phase that
  // wants them, nothing is asked of the model.
  expect_one_line_with(refusal(head + "{name: phased, params: {explore: region_curiosity}}\n", &rt),
                       {"exp.yaml:5:", "phased", "prediction error", "members_model"});
  EXPECT_EQ(refusal(head + "phased\n", &rt), "");
  // A model with a distribution can measure it (null_model's: nothing known).
  EXPECT_EQ(refusal("env: two_rooms\nagent:\n  model: null_model\n  planner: uct_planner\n"
                    "  explorer: region_curiosity\n"),
            "");
}

std::string members_config(const std::string& explorer) {
  return "env: {name: two_rooms, params: {stochastic: false}}\n"
         "agent:\n"
         "  model: {name: members_model, params: {members: 3}}\n"
         "  planner: {name: uct_planner, params: {max_depth: 1, alpha: 1}}\n"
         "  explorer: " + explorer + "\n";
}

double member_reward(uint32_t member, uint32_t action) {
  return action == member % 4 ? 10.0 + member : static_cast<double>(member);
}

TEST(ExplorationViews, OptimisticViewPlansMembersAsActionsAndMergesByMax) {
  Runtime rt(with_fixtures());
  const Config cfg = parse_config(members_config("boss_like"), "exp.yaml");
  Agent agent = compose(rt, cfg, 5);
  ASSERT_EQ(agent.planning_spec_c.spec().num_actions(), 12u) << "3 members x 4 actions";
  EXPECT_EQ(agent.planning_spec_c.spec().actions[5], agent.spec.actions[1] + "@1");
  detail::ExplorationPlanning planning(agent, nullptr);
  const std::vector<double> s = {1, 1};
  const std::vector<uint32_t> h;
  tx::Rng rng(3);
  planning.plan(agent.model.c(), s, h, 3000, 0, 0, rng, detail::kActSlot, 0);
  // Planning action p is action p mod 4 of member p / 4 (Alg. 5.2).
  std::vector<double> raw(12);
  tx::PlannerRef(agent.planner).action_values(s.data(), h.data(), 0, raw.data());
  for (uint32_t p = 0; p < 12; ++p) EXPECT_DOUBLE_EQ(raw[p], member_reward(p / 4, p % 4)) << "planning action " << p;
  // Eq. 10: action 2's best member is member 2 (12); no other action reaches it.
  for (int i = 0; i < 20; ++i) EXPECT_EQ(planning.choose(s, h, rng), 2u);
}

TEST(ExplorationViews, MemberViewPlansOneMemberPerEpisode) {
  Runtime rt(with_fixtures());
  const Config cfg = parse_config(members_config("bayesian_dp_like"), "exp.yaml");
  Agent agent = compose(rt, cfg, 5);
  EXPECT_EQ(agent.planning_spec_c.spec().num_actions(), 4u);
  detail::ExplorationPlanning planning(agent, nullptr);
  const tx::ExplorerRef explorer(agent.explorer);
  const std::vector<double> s = {1, 1};
  const std::vector<uint32_t> h;
  tx::Rng rng(3);
  std::vector<bool> seen(3, false);
  for (int episode = 0; episode < 12; ++episode) {
    const uint32_t member = explorer.view_member(3);
    seen[member] = true;
    planning.plan(agent.model.c(), s, h, 400, 0, 0, rng, detail::kActSlot, 0);
    std::vector<double> q(4);
    tx::PlannerRef(agent.planner).action_values(s.data(), h.data(), 0, q.data());
    for (uint32_t a = 0; a < 4; ++a)
      EXPECT_DOUBLE_EQ(q[a], member_reward(member, a)) << "episode " << episode << ", member " << member;
    EXPECT_EQ(planning.choose(s, h, rng), member % 4);
    planning.episode_end(0);
  }
  EXPECT_TRUE(seen[0] && seen[1] && seen[2]) << "12 episodes drew only some of the 3 members";
}

TEST(ExplorationViews, EveryObjectiveGetsAPlannerOfItsOwn) {
  Runtime rt;
  Agent ee = compose(rt, parse_config(agent_config("{name: texplore_ee, params: {v_min: 0}}", kSeq), "e.yaml"), 1);
  EXPECT_EQ(ee.objective_planners.size(), 1u);
  Agent leo = compose(
      rt,
      parse_config(agent_config("{name: leo, params: {strategies: [greedy, boltzmann, vanir_novelty_only]}}", kSeq),
                   "l.yaml"),
      1);
  EXPECT_EQ(leo.objective_planners.size(), 3u + 4u) << "pi_x and 3 + 2n strategies, n = 2";
  Agent plain = compose(rt, parse_config(agent_config("boltzmann", kSeq), "b.yaml"), 1);
  EXPECT_TRUE(plain.objective_planners.empty());
}

// Deterministic, objectives plan rollouts_per_step each, or share it with
// objective_rollouts: shared (rounded up), as a timed run shares its time.
TEST(ExplorationViews, ObjectivesShareTheRolloutBudgetWhenAsked) {
  const std::string leo = "{name: leo, params: {strategies: [greedy, vanir_novelty_only], feature_strategies: false}}";
  // The planning calls of the first episode (one per step, and one more in
  // the sequential architecture) and the rollouts per call.
  auto per_call = [&](const std::string& arch) {
    Runtime rt;
    const TrialResult r = run_trial(rt, parse_config(agent_config(leo, arch), "exp.yaml"), 0, nullptr, nullptr);
    EXPECT_FALSE(r.failed) << r.error;
    const auto& e = r.episodes.at(0);
    for (uint64_t calls : {uint64_t{e.steps}, uint64_t{e.steps} + 1})
      if (calls > 0 && e.rollouts % calls == 0) return e.rollouts / calls;
    ADD_FAILURE() << arch << ": " << e.rollouts << " rollouts in " << e.steps << " steps";
    return uint64_t{0};
  };
  // pi_x and 2 strategies: 3 objectives, 10 rollouts each or ceil(10 / 3) = 4.
  for (const std::string type : {"sequential", "rtmba"}) {
    const std::string arch = "{type: " + type + ", deterministic: true, rollouts_per_step: 10";
    EXPECT_EQ(per_call(arch + "}"), 30u) << type;
    EXPECT_EQ(per_call(arch + ", objective_rollouts: shared}"), 12u) << type;
  }
  const Config plain = parse_config(agent_config("greedy", "{objective_rollouts: shared, rollouts_per_step: 10}"), "e");
  EXPECT_EQ(plain.architecture.rollouts_per_objective(1), 10u);
  try {
    parse_config(agent_config("greedy", "{objective_rollouts: half}"), "exp.yaml");
    FAIL() << "objective_rollouts: half accepted";
  } catch (const tx::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exp.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find("expected each or shared, got 'half'"), std::string::npos) << what;
  }
}

// Explore mode plans on 1.0 for unvisited state-actions: in a model that
// knows nothing yet every state-action is unvisited, so with V_min above
// any return the explore values are positive and the exploit values are not.
TEST(ExplorationViews, ExploreObjectivePlansTheIntrinsicReward) {
  Runtime rt;
  const Config cfg = parse_config(agent_config("{name: texplore_ee, params: {v_min: 1000}}", kSeq,
                                               "{name: texplore_model, params: {learner: c45_tree}}"),
                                  "e.yaml");
  Agent agent = compose(rt, cfg, 2);
  tx::ModelRef(agent.model).update({tx::Experience{{1, 1}, {}, 0, {1, 2}, -1.0, false}});
  detail::ExplorationPlanning planning(agent, nullptr);
  const std::vector<double> s = {1, 1};
  const std::vector<uint32_t> h;
  tx::Rng rng(4);
  planning.plan(agent.model.c(), s, h, 200, 0, 0, rng, detail::kActSlot, 0);
  std::vector<double> exploit(4), explore(4);
  tx::PlannerRef(agent.planner).action_values(s.data(), h.data(), 0, exploit.data());
  tx::PlannerRef(agent.objective_planners[0]).action_values(s.data(), h.data(), 0, explore.data());
  for (uint32_t a = 0; a < 4; ++a) {
    EXPECT_LE(exploit[a], 0.0) << a;
    EXPECT_GT(explore[a], 0.0) << a;
  }
}

// A least-visited state-action is worth explore_reward once: the explore
// objective's step there ends the simulated trajectory (abi.h
// tx_planning_reward.ends). The model here has seen one self-loop, so it
// predicts a self-loop for every action; without the end, an unvisited
// action would be paid on every step of the loop, up to 1 / (1 - gamma).
TEST(ExplorationViews, ExploreRewardOfALeastVisitedStateActionIsPaidOnce) {
  Runtime rt;
  const Config cfg = parse_config(agent_config("{name: texplore_ee, params: {v_min: 1000}}", kSeq,
                                               "{name: texplore_model, params: {learner: c45_tree}}"),
                                  "e.yaml");
  Agent agent = compose(rt, cfg, 2);
  tx::ModelRef(agent.model).update({tx::Experience{{1, 1}, {}, 0, {1, 1}, -1.0, false}});
  detail::ExplorationPlanning planning(agent, nullptr);
  const std::vector<double> s = {1, 1};
  const std::vector<uint32_t> h;
  tx::Rng rng(4);
  planning.plan(agent.model.c(), s, h, 400, 0, 0, rng, detail::kActSlot, 0);
  std::vector<double> explore(4);
  tx::PlannerRef(agent.objective_planners[0]).action_values(s.data(), h.data(), 0, explore.data());
  EXPECT_LE(explore[0], 1.0) << "the visited action: at most the discounted reward of the next step";
  for (uint32_t a = 1; a < 4; ++a) {
    EXPECT_GT(explore[a], 0.5) << a;
    EXPECT_LE(explore[a], 1.0 + 1e-12) << a << ": paid once, not once per step of the predicted loop";
  }
}

// --- presets ------------------------------------------------------------------

std::vector<fs::path> preset_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(TEXPLORE_SOURCE_DIR) / "experiments/presets"))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Presets, EveryPresetComposes) {
  const auto files = preset_files();
  ASSERT_GE(files.size(), 8u);
  for (const auto& f : files) {
    Runtime rt;
    try {
      const Config cfg = load_config(f.string());
      load_config_plugins(rt, cfg);
      compose(rt, cfg, 1);
    } catch (const tx::Error& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
}

// LEO's strategies named after the VANIR presets are the presets' intrinsic rewards.
TEST(Presets, LeoPresetStrategiesMatchTheVanirPresetFiles) {
  int checked = 0;
  for (const auto& f : preset_files()) {
    const std::string name = f.stem().string();
    if (name.rfind("vanir_", 0) != 0) continue;
    const Config cfg = load_config(f.string());
    ASSERT_EQ(cfg.explorer.name, "vanir") << f;
    const ParamNode& p = *cfg.explorer.params;
    auto coefficient = [&](const char* key) { return p.get(key) ? p.get(key)->scalar : std::string("0"); };
    Runtime rt;
    Agent leo = compose(rt,
                        parse_config(agent_config("{name: leo, params: {strategies: [" + name +
                                                      "], feature_strategies: false}}",
                                                  kSeq),
                                     "l.yaml"),
                        1);
    Agent vanir = compose(rt,
                          parse_config(agent_config("{name: vanir, params: {v: " + coefficient("v") +
                                                        ", n: " + coefficient("n") + ", u: " + coefficient("u") +
                                                        ", task_reward: replace}}",
                                                    kSeq),
                                       "v.yaml"),
                          1);
    for (double visits : {0.0, 3.0}) {
      const tx::ModelStats st{3, 0.7, 0.35, 0.6, visits};
      const double s[2] = {1, 1}, next[2] = {1, 2};
      tx::PlanningStep step;
      step.state = s;
      step.next_state = next;
      step.reward = -1;
      step.stats = &st;
      EXPECT_DOUBLE_EQ(tx::ExplorerRef(leo.explorer).objective_reward(1, step).of(-1),
                       tx::ExplorerRef(vanir.explorer).planning_reward(step).of(-1))
          << name;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

// A strategy list's plugin choices get their defaults in the resolved
// configuration, in place, and it reads back.
TEST(Presets, LeoResolvedConfigurationReadsBack) {
  Runtime rt;
  const Config cfg = parse_config(
      agent_config("{name: leo, params: {strategies: [greedy, {name: vanir, params: {v: 2}}, vanir_low_vn]}}", kSeq),
      "l.yaml");
  compose(rt, cfg, 1);
  const std::string resolved = resolved_config_yaml(cfg, &rt);
  EXPECT_NE(resolved.find("name: greedy"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("task_reward: add"), std::string::npos) << "vanir's defaults filled in:\n" << resolved;
  const size_t line = resolved.find("params: {strategies: [");
  ASSERT_NE(line, std::string::npos) << resolved;
  const std::string params = resolved.substr(line, resolved.find('\n', line) - line);
  EXPECT_EQ(params.find("strategies["), std::string::npos) << "a list item written as a key: " << params;
  const Config back = parse_config(resolved, "r.yaml");
  Runtime rt2;
  Agent again = compose(rt2, back, 1);
  EXPECT_EQ(again.objective_planners.size(), 3u + 4u);
}

}  // namespace

// --- model-free agents: a planner that observes the real experience --------

namespace {

std::string model_free_config(const std::string& planner, const std::string& model, const std::string& arch) {
  return "env: {name: two_rooms, params: {stochastic: true}}\n"
         "agent:\n"
         "  model: " + model + "\n"
         "  planner: " + planner + "\n"
         "  explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}\n"
         "architecture: " + arch + "\n"
         "experiment: {episodes: 3, max_steps: 60, seed: 21}\n";
}

}  // namespace

// Q-learning, SARSA(lambda) and Dyna-Q learn through the host's observe
// calls in the sequential architecture and in RTMBA, deterministic runs
// repeating bit for bit, and the real-time loop runs.
TEST(ModelFree, QLearningSarsaAndDynaRunInEveryArchitecture) {
  const std::vector<std::pair<std::string, std::string>> agents = {
      {"{name: q_learning, params: {nbins: [0]}}", "null_model"},
      {"{name: q_learning, params: {algorithm: sarsa, lambda: 0.9, nbins: [0]}}", "null_model"},
      {"{name: q_learning, params: {nbins: [0], dyna_updates: 20}}", "{name: tabular_model, params: {optimistic: false}}"},
  };
  for (const auto& [planner, model] : agents) {
    for (const char* arch : {"{type: sequential, deterministic: true, rollouts_per_step: 20}",
                             "{type: rtmba, deterministic: true, rollouts_per_step: 20}"}) {
      const Config cfg = parse_config(model_free_config(planner, model, arch), "exp.yaml");
      Runtime rt1, rt2;
      const TrialResult a = run_trial(rt1, cfg, 0, nullptr, nullptr);
      const TrialResult b = run_trial(rt2, cfg, 0, nullptr, nullptr);
      ASSERT_FALSE(a.failed) << planner << " " << arch << ": " << a.error;
      ASSERT_EQ(a.episodes.size(), 3u);
      EXPECT_TRUE(summary(a) == summary(b)) << planner << " " << arch;
    }
    const Config rt_cfg = parse_config(
        model_free_config(planner, model, "{type: rtmba, deterministic: false, action_rate_hz: 200}"), "exp.yaml");
    Runtime rt;
    const TrialResult r = run_trial(rt, rt_cfg, 0, nullptr, nullptr);
    ASSERT_FALSE(r.failed) << planner << ": " << r.error;
    for (const auto& e : r.episodes) EXPECT_GT(e.steps, 0u);
  }
}

// The values the explorer acts on come from the observed experience alone:
// with null_model nothing is ever planned, yet Q-learning's returns improve
// over a run of Two Room episodes.
TEST(ModelFree, QLearningImprovesWithoutAModel) {
  const Config cfg = parse_config(
      "env: {name: two_rooms, params: {stochastic: false}}\n"
      "agent:\n"
      "  model: null_model\n"
      "  planner: {name: q_learning, params: {alpha: 0.5, nbins: [0]}}\n"
      "  explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}\n"
      "architecture: {type: sequential, deterministic: true, rollouts_per_step: 1}\n"
      "experiment: {episodes: 150, seed: 4}\n",
      "exp.yaml");
  Runtime rt;
  const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
  ASSERT_FALSE(r.failed) << r.error;
  double first = 0, last = 0;
  for (int e = 0; e < 10; ++e) first += r.episodes[e].episode_return / 10;
  for (int e = 140; e < 150; ++e) last += r.episodes[e].episode_return / 10;
  EXPECT_GT(last, first + 50) << first << " -> " << last;
  EXPECT_GT(last, -40);
  EXPECT_EQ(r.episodes.back().rollouts, 0u);  // nothing planned
}

// Under TSan: a model-free planner's observe (act thread) runs while its
// plan (two planning threads) does Dyna updates, and RTDP's and parallel
// value iteration's tables are read and written from several threads.
TEST(ModelFree, ConcurrentPlanningThreadsInRealTimeRtmba) {
  const std::vector<std::pair<std::string, std::string>> agents = {
      {"{name: q_learning, params: {nbins: [0], dyna_updates: 50}}", "{name: tabular_model, params: {optimistic: false}}"},
      {"{name: rtdp, params: {nbins: [0], max_depth: 20}}", "{name: tabular_model, params: {known_count: 2}}"},
      {"{name: value_iteration, params: {mode: parallel, nbins: [0]}}", "{name: tabular_model, params: {known_count: 2}}"},
  };
  for (const auto& [planner, model] : agents) {
    const Config cfg = parse_config(
        model_free_config(planner, model, "{type: rtmba, deterministic: false, action_rate_hz: 200, planning_threads: 2}"),
        "exp.yaml");
    Runtime rt;
    const TrialResult r = run_trial(rt, cfg, 0, nullptr, nullptr);
    ASSERT_FALSE(r.failed) << planner << ": " << r.error;
    ASSERT_EQ(r.episodes.size(), 3u);
    for (const auto& e : r.episodes) EXPECT_GT(e.steps, 0u);
  }
}
