// The host's side of the boundary: per-trial sessions (each its own clock,
// one loader for all), host extensions, and the resolved configuration that
// records every default, nested ones included, and what was loaded.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/param_tree.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

using texplore::Runtime;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Runtime::Options quiet() {
  Runtime::Options o;
  o.log = [](texplore::LogLevel, const std::string&, const std::string&) {};
  return o;
}

TEST(HostServices, SessionsHaveClocksOfTheirOwn) {
  Runtime rt(quiet());
  auto a = rt.new_session(), b = rt.new_session();
  a->use_virtual_clock(true);
  b->use_virtual_clock(true);
  const uint64_t a0 = a->now_ns(), b0 = b->now_ns();
  a->advance_virtual_clock(1000);
  EXPECT_EQ(a->now_ns(), a0 + 1000);
  EXPECT_EQ(b->now_ns(), b0) << "advancing one session's clock moved another's";
  // Objects see their session's clock through the host services they got.
  const tx_host* ha = a->host();
  EXPECT_EQ(ha->now_ns(ha->host_data), a0 + 1000);
  EXPECT_NE(a->host(), b->host());
  // Both sessions create from the one registry.
  EXPECT_NO_THROW(a->create(TX_KIND_ENV, "two_rooms", {}));
  EXPECT_NO_THROW(b->create(TX_KIND_ENV, "two_rooms", {}));
}

// Deterministic trials run at the same time on one Runtime give exactly what
// they give one after the other: each trial's virtual clock is its own.
TEST(HostServices, ConcurrentDeterministicTrialsOnOneRuntimeRepeat) {
  Runtime rt(quiet());
  const texplore::Config cfg = texplore::parse_config(R"(
env: {name: two_rooms, params: {stochastic: true}}
agent: {model: tabular_model, planner: {name: uct_planner, params: {max_depth: 20}}, explorer: epsilon_greedy}
architecture: {type: rtmba, deterministic: true, rollouts_per_step: 30}
experiment: {trials: 4, episodes: 3, seed: 11, max_steps: 100})",
                                                      "sessions.yaml");
  std::vector<texplore::TrialResult> alone, together(4);
  for (uint32_t t = 0; t < 4; ++t) alone.push_back(texplore::run_trial(rt, cfg, t, nullptr, nullptr));
  std::vector<std::thread> threads;
  for (uint32_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] { together[t] = texplore::run_trial(rt, cfg, t, nullptr, nullptr); });
  for (auto& th : threads) th.join();
  for (uint32_t t = 0; t < 4; ++t) {
    ASSERT_FALSE(alone[t].failed) << alone[t].error;
    ASSERT_FALSE(together[t].failed) << together[t].error;
    ASSERT_EQ(alone[t].episodes.size(), together[t].episodes.size());
    for (size_t e = 0; e < alone[t].episodes.size(); ++e) {
      EXPECT_EQ(alone[t].episodes[e].episode_return, together[t].episodes[e].episode_return)
          << "trial " << t << " episode " << e;
      EXPECT_EQ(alone[t].episodes[e].steps, together[t].episodes[e].steps);
    }
  }
}

TEST(HostServices, HostExtensionsAnswerByIdAndNullOtherwise) {
  Runtime rt(quiet());
  const tx_host* host = rt.host();
  ASSERT_NE(host->get_extension, nullptr);
  EXPECT_EQ(host->get_extension(host->host_data, "org.texplore.host.no_such_extension"), nullptr);
  EXPECT_EQ(host->get_extension(host->host_data, nullptr), nullptr);

  tx::Host view(host);
  tx::FactoryView f;
  ASSERT_TRUE(view.find_plugin("random_forest", f));
  EXPECT_EQ(f.kind, static_cast<uint32_t>(TX_KIND_LEARNER));
  EXPECT_EQ(f.id, "org.texplore.learner.random_forest");
  EXPECT_TRUE(f.declares_features);
  EXPECT_TRUE(f.has(TX_FEATURE_LEARNER_FEATURE_DROP));
  EXPECT_FALSE(view.find_plugin("no_such_plugin", f));

  // The loader extension refuses what an explicit load refuses.
  try {
    view.load_plugin_file("/no/such/plugin.so");
    FAIL() << "loaded a file that does not exist";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_NOT_FOUND) << e.what();
    EXPECT_TRUE(contains(e.what(), "/no/such/plugin.so: no such plugin file")) << e.what();
  }
}

// The resolved configuration names every default, those of the learners a
// model creates from its parameters too, and what was loaded; read back, it
// composes the same agent.
TEST(HostServices, TheResolvedConfigurationRecordsNestedDefaultsAndProvenance) {
  Runtime rt(quiet());
  const texplore::Config cfg = texplore::parse_config(R"(
env: mountain_car
agent:
  model: {name: texplore_model, params: {learner: {name: random_forest, params: {trees: 2, tree: m5_tree}}}}
  planner: uct_planner
experiment: {trials: 1, episodes: 1})",
                                                      "resolved.yaml");
  texplore::compose(rt, cfg, texplore::trial_seed(cfg, 0));
  const std::string text = texplore::resolved_config_yaml(cfg, &rt);
  const texplore::Config back = texplore::parse_config(text, "config.resolved.yaml");
  const texplore::ParamNode& model = *back.model.params;
  // The forest as written, with its own defaults filled in...
  const texplore::ParamNode* learner = model.get("learner");
  ASSERT_NE(learner, nullptr) << text;
  ASSERT_NE(learner->get("params"), nullptr) << text;
  const texplore::ParamNode& forest = *learner->get("params");
  EXPECT_EQ(learner->get("name")->scalar, "random_forest");
  EXPECT_EQ(forest.get("trees")->scalar, "2");
  ASSERT_NE(forest.get("sample_prob"), nullptr) << "a forest default is missing:\n" << text;
  // ...and its member's, two levels down.
  const texplore::ParamNode* tree = forest.get("tree");
  ASSERT_NE(tree, nullptr);
  ASSERT_EQ(tree->type, TX_NODE_MAP) << text;
  EXPECT_EQ(tree->get("name")->scalar, "m5_tree");
  ASSERT_NE(tree->get("params"), nullptr) << text;
  EXPECT_NE(tree->get("params")->get("min_examples_to_split"), nullptr) << "a member default is missing:\n" << text;
  // Defaults of the model itself are there too.
  EXPECT_NE(model.get("reward_learner"), nullptr) << text;
  // Provenance: every plugin used, with its file.
  EXPECT_TRUE(contains(text, "provenance:")) << text;
  for (const char* p : {"mountain_car", "texplore_model", "random_forest", "m5_tree", "uct_planner", "greedy"}) {
    const texplore::PluginInfo* info = rt.find(p);
    ASSERT_NE(info, nullptr);
    EXPECT_TRUE(contains(text, "plugin: " + std::string(p) + ",")) << p << " is not recorded:\n" << text;
    EXPECT_TRUE(contains(text, info->file)) << text;
  }
  EXPECT_TRUE(contains(text, "instance: agent.model.params.learner.params.tree, kind: learner, plugin: m5_tree"))
      << text;
  // Read back, it composes (and resolves to the same text).
  Runtime again(quiet());
  texplore::compose(again, back, texplore::trial_seed(back, 0));
  EXPECT_EQ(texplore::resolved_config_yaml(back, &again), text);
}

}  // namespace
