// Binaries built against the released ABI 1.0 (test/fixtures/abi10/legacy.c,
// compiled from the frozen 1.0 header) load and run in this host: every kind,
// alone and mixed with current plugins, in both architectures, through
// copies and destruction, with 1.0's contracts (an explorer that answers
// TX_ERR_UNSUPPORTED for its bonus, no extensions, no features).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

using texplore::Runtime;

Runtime::Options with_legacy() {
  Runtime::Options o;
  o.extra_paths = {TX_FIXTURE_ABI10_DIR};
  o.log = [](texplore::LogLevel, const std::string&, const std::string&) {};
  return o;
}

Runtime& runtime() {
  static Runtime rt(with_legacy());
  return rt;
}

// Runs one trial of an experiment written as YAML; fails on a failed trial.
texplore::TrialResult run(const std::string& yaml) {
  const texplore::Config cfg = texplore::parse_config(yaml, "abi10_compat.yaml");
  texplore::TrialResult r = texplore::run_trial(runtime(), cfg, 0, nullptr, nullptr);
  EXPECT_FALSE(r.failed) << r.error;
  return r;
}

double mean_return(const texplore::TrialResult& r, size_t from) {
  double sum = 0;
  size_t n = 0;
  for (size_t i = from; i < r.episodes.size(); ++i, ++n) sum += r.episodes[i].episode_return;
  return n ? sum / static_cast<double>(n) : 0.0;
}

TEST(Abi10Compat, EveryKindLoadsAsAbi10) {
  for (const char* name : {"legacy_chain", "legacy_mean", "legacy_table", "legacy_lookahead", "legacy_greedy"}) {
    const texplore::PluginInfo* info = runtime().find(name);
    ASSERT_NE(info, nullptr) << name << " not loaded; problems: "
                             << (runtime().problems().empty() ? "none" : runtime().problems()[0]);
    EXPECT_EQ(info->abi_major, 1);
    EXPECT_EQ(info->abi_minor, 0);
    EXPECT_TRUE(info->id.empty()) << "a 1.0 factory has no id field";
    EXPECT_TRUE(info->features.empty());
  }
}

// The whole agent from 1.0 binaries learns the chain's optimum: 4 steps from
// position 0, returns -1, -1, -1, 0.
TEST(Abi10Compat, AnAgentMadeOfAbi10PluginsLearns) {
  const auto r = run(R"(
env: legacy_chain
agent: {model: legacy_table, planner: legacy_lookahead, explorer: legacy_greedy}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 20}
experiment: {trials: 1, episodes: 12, seed: 3})");
  ASSERT_EQ(r.episodes.size(), 12u);
  EXPECT_DOUBLE_EQ(mean_return(r, 6), -3.0);
  EXPECT_TRUE(r.episodes.back().terminated);
}

TEST(Abi10Compat, Abi10PluginsRunInDeterministicRtmbaAndRepeat) {
  const std::string yaml = R"(
env: legacy_chain
agent: {model: legacy_table, planner: legacy_lookahead, explorer: legacy_greedy}
architecture: {type: rtmba, deterministic: true, rollouts_per_step: 20}
experiment: {trials: 1, episodes: 10, seed: 5})";
  const auto a = run(yaml), b = run(yaml);
  ASSERT_EQ(a.episodes.size(), 10u);
  ASSERT_EQ(b.episodes.size(), 10u);
  for (size_t i = 0; i < a.episodes.size(); ++i) {
    EXPECT_EQ(a.episodes[i].episode_return, b.episodes[i].episode_return) << "episode " << i;
    EXPECT_EQ(a.episodes[i].steps, b.episodes[i].steps) << "episode " << i;
  }
  EXPECT_DOUBLE_EQ(mean_return(a, 5), -3.0);
}

// 1.0 and current plugins in one agent: a 1.0 env with a current model and
// planner; a current env with the 1.0 explorer under UCT (which then asks
// the 1.0 explorer for a bonus it answers with TX_ERR_UNSUPPORTED); and a
// current model built from the 1.0 learner, created through the host.
TEST(Abi10Compat, Abi10AndCurrentPluginsMix) {
  auto r = run(R"(
env: legacy_chain
agent: {model: {name: tabular_model, params: {known_count: 1}}, planner: value_iteration, explorer: greedy}
experiment: {trials: 1, episodes: 10, seed: 1})");
  EXPECT_DOUBLE_EQ(mean_return(r, 5), -3.0);

  r = run(R"(
env: {name: two_rooms, params: {stochastic: false}}
agent: {model: tabular_model, planner: {name: uct_planner, params: {max_depth: 30}}, explorer: legacy_greedy}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 50}
experiment: {trials: 1, episodes: 3, seed: 2, max_steps: 200})");
  EXPECT_EQ(r.episodes.size(), 3u);

  r = run(R"(
env: legacy_chain
agent:
  model: {name: texplore_model, params: {learner: legacy_mean}}
  planner: {name: uct_planner, params: {max_depth: 10}}
  explorer: legacy_greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 20}
experiment: {trials: 1, episodes: 2, seed: 4})");
  EXPECT_EQ(r.episodes.size(), 2u);
}

// Copy and destroy go through the named object header; a 1.0 vtable has no
// get_extension, so a 1.0 object offers no extension; its state contract
// (no step after the episode ended) still reaches the caller.
TEST(Abi10Compat, Abi10ObjectsCopyDestroyAndRefuse) {
  tx::Object env = runtime().create(TX_KIND_ENV, "legacy_chain", {});
  tx::EnvRef e(env);
  double obs[1];
  e.reset(1, obs);
  for (int i = 0; i < 3; ++i) e.step(1, obs);
  tx::Object copy = env;  // deep copy through the 1.0 copy function
  EXPECT_TRUE(tx::EnvRef(copy).step(1, obs).terminated);
  EXPECT_EQ(obs[0], 4.0);
  EXPECT_FALSE(e.step(0, obs).terminated);  // the original is where it was
  EXPECT_EQ(obs[0], 2.0);
  try {
    tx::EnvRef(copy).step(0, obs);
    FAIL() << "a step after the end was accepted";
  } catch (const tx::Error& err) {
    EXPECT_EQ(err.status(), TX_ERR_STATE) << err.what();
  }
  EXPECT_EQ(env.extension("com.example.anything"), nullptr);
  EXPECT_EQ(tx::vtable_get_extension(env.c()->kind, env.c()->vtable), nullptr);
}

// A current plugin's extension is reachable through the same handle.
TEST(Abi10Compat, CurrentPluginsAnswerExtensions) {
  runtime().load_file(TX_FIXTURE_REFERENCE_DIR "/tx_fixture_counting_env.so");
  tx::Object env = runtime().create(TX_KIND_ENV, "fixture_counting_env", {});
  struct Counter {
    uint32_t struct_size;
    uint64_t (*steps)(const void*);
  };
  const auto* counter = static_cast<const Counter*>(env.extension("com.example.fixture.step_counter"));
  ASSERT_NE(counter, nullptr);
  ASSERT_GE(counter->struct_size, sizeof(Counter));
  tx::EnvRef e(env);
  double obs[1];
  e.reset(1, obs);
  e.step(0, obs);
  e.step(0, obs);
  EXPECT_EQ(counter->steps(env.c()->instance), 2u);
  EXPECT_EQ(env.extension("com.example.fixture.no_such_extension"), nullptr);
  EXPECT_EQ(env.extension(""), nullptr);
}

}  // namespace
