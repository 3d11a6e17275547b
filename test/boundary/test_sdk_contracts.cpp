// The contracts the SDK enforces so that a plugin author cannot break them by
// accident, checked on real plugins through the real ABI: the env state
// contract, exceptions caught in functions without an error channel,
// optional functions that are really absent, integer widths, the one
// plugin-choice reader, ids and features.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/param_tree.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

using texplore::CreateRequest;
using texplore::Runtime;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

struct Logged {
  std::mutex mutex;
  std::vector<std::string> lines;
};

Runtime::Options options(Logged* log = nullptr) {
  Runtime::Options o;
  o.extra_paths = {TX_BOUNDARY_FIXTURE_DIR, TX_FIXTURE_REFERENCE_DIR};
  o.log_level = texplore::LogLevel::debug;
  o.log = [log](texplore::LogLevel level, const std::string& source, const std::string& message) {
    if (!log || level < texplore::LogLevel::warning) return;
    std::lock_guard<std::mutex> lock(log->mutex);
    log->lines.push_back(source + ": " + message);
  };
  return o;
}

Runtime& shared_runtime() {
  static Runtime rt(options());
  return rt;
}

tx::EnvSpecMirror two_action_env() {
  tx::EnvSpec s;
  s.name = "tiny";
  s.features = {{"x", 0, 3, true}};
  s.actions = {"a", "b"};
  s.reward_min = -1;
  s.reward_max = 0;
  return tx::EnvSpecMirror(s);
}

tx::Object make(Runtime& rt, tx_kind kind, const std::string& name, const std::string& yaml = "{}",
                const tx_env_spec* env = nullptr) {
  CreateRequest req;
  req.params_yaml = yaml;
  req.env = env;
  req.instance_name = "test." + name;
  return rt.create(kind, name, req);
}

template <class F>
tx::Error refusal(F&& f) {
  try {
    f();
  } catch (const tx::Error& e) {
    return e;
  }
  ADD_FAILURE() << "was accepted";
  return tx::Error(TX_OK, "");
}

// ---- the env state contract ----------------------------------------------

TEST(SdkContracts, StepBeforeTheFirstResetIsRefused) {
  for (const char* name : {"fixture_nameless_env", "two_rooms", "mountain_car"}) {
    tx::Object env = make(shared_runtime(), TX_KIND_ENV, name);
    tx::EnvRef e(env);
    std::vector<double> obs(e.spec().num_features());
    const tx::Error err = refusal([&] { e.step(0, obs.data()); });
    EXPECT_EQ(err.status(), TX_ERR_STATE) << name << ": " << err.what();
    EXPECT_TRUE(contains(err.what(), "step before the first reset")) << name << ": " << err.what();
    e.reset(1, obs.data());
    EXPECT_NO_THROW(e.step(0, obs.data())) << name;
  }
}

TEST(SdkContracts, StepAfterTheEpisodeEndedIsRefusedUntilReset) {
  tx::Object env = make(shared_runtime(), TX_KIND_ENV, "fixture_nameless_env", "{length: 2}");
  tx::EnvRef e(env);
  double obs[1];
  e.reset(1, obs);
  EXPECT_FALSE(e.step(0, obs).terminated);
  EXPECT_TRUE(e.step(0, obs).terminated);
  tx::Error err = refusal([&] { e.step(0, obs); });
  EXPECT_EQ(err.status(), TX_ERR_STATE) << err.what();
  EXPECT_TRUE(contains(err.what(), "after the episode terminated")) << err.what();
  // A copy of an ended env is ended too; a reset starts a new episode.
  tx::Object copy = env;
  EXPECT_EQ(refusal([&] { tx::EnvRef(copy).step(0, obs); }).status(), TX_ERR_STATE);
  e.reset(2, obs);
  EXPECT_NO_THROW(e.step(1, obs));

  // Truncation (the counting env has no terminal state, only its cap).
  tx::Object counting = make(shared_runtime(), TX_KIND_ENV, "fixture_counting_env", "{length: 1}");
  tx::EnvRef c(counting);
  c.reset(1, obs);
  EXPECT_TRUE(c.step(0, obs).truncated);
  err = refusal([&] { c.step(0, obs); });
  EXPECT_EQ(err.status(), TX_ERR_STATE);
  EXPECT_TRUE(contains(err.what(), "after the episode was truncated")) << err.what();
}

TEST(SdkContracts, AnEmptySpecNameBecomesThePluginName) {
  tx::Object env = make(shared_runtime(), TX_KIND_ENV, "fixture_nameless_env");
  EXPECT_EQ(tx::EnvRef(env).spec().name, "fixture_nameless_env");
}

// ---- functions without an error channel -----------------------------------

TEST(SdkContracts, ExceptionsInVoidFunctionsAreCaughtAndLogged) {
  Logged log;
  Runtime rt(options(&log));
  const tx::EnvSpecMirror env = two_action_env();
  tx::Object explorer = make(rt, TX_KIND_EXPLORER, "fixture_throwing_explorer", "{}", env.c());
  tx::Object planner = make(rt, TX_KIND_PLANNER, "fixture_throwing_planner", "{}", env.c());
  EXPECT_NO_FATAL_FAILURE(tx::ExplorerRef(explorer).episode_end(1.0));
  EXPECT_NO_FATAL_FAILURE(tx::PlannerRef(planner).model_changed());
  ASSERT_EQ(log.lines.size(), 2u);
  EXPECT_TRUE(contains(log.lines[0], "fixture_throwing_explorer: episode_end threw: episode_end failed, deliberately"))
      << log.lines[0];
  EXPECT_TRUE(contains(log.lines[1], "fixture_throwing_planner: model_changed threw: model_changed failed, deliberately"))
      << log.lines[1];
}

// ---- optional functions are absent unless offered --------------------------

const tx_object* object_of(const tx::Object& o) { return o.c(); }

TEST(SdkContracts, OptionalFunctionsAreNullUnlessTheClassOffersThem) {
  Runtime& rt = shared_runtime();
  const tx::EnvSpecMirror env = two_action_env();
  auto explorer_vt = [](const tx::Object& o) { return static_cast<const tx_explorer_vtable*>(object_of(o)->vtable); };
  tx::Object greedy = make(rt, TX_KIND_EXPLORER, "greedy", "{}", env.c());
  tx::Object eps = make(rt, TX_KIND_EXPLORER, "epsilon_greedy", "{}", env.c());
  EXPECT_EQ(explorer_vt(greedy)->planning_bonus, nullptr) << "greedy offers no planning bonus";
  EXPECT_EQ(explorer_vt(greedy)->episode_end, nullptr) << "greedy ignores episode ends";
  EXPECT_FALSE(tx::ExplorerRef(greedy).has_bonus());
  EXPECT_EQ(explorer_vt(eps)->planning_bonus, nullptr);
  EXPECT_NE(explorer_vt(eps)->episode_end, nullptr) << "epsilon_greedy decays epsilon at episode ends";

  auto learner_vt = [](const tx::Object& o) { return static_cast<const tx_learner_vtable*>(object_of(o)->vtable); };
  CreateRequest req;
  req.inputs = {{"x", 0, 3, true}};
  tx::Object tree = rt.create(TX_KIND_LEARNER, "c45_tree", req);
  tx::Object forest = rt.create(TX_KIND_LEARNER, "random_forest", req);
  EXPECT_EQ(learner_vt(tree)->predict_member, nullptr);
  EXPECT_EQ(learner_vt(tree)->num_members, nullptr);
  EXPECT_NE(learner_vt(forest)->predict_member, nullptr);
  EXPECT_EQ(tx::LearnerRef(forest).members(), 5u);
  EXPECT_EQ(tx::LearnerRef(tree).members(), 1u);

  auto env_vt = [](const tx::Object& o) { return static_cast<const tx_env_vtable*>(object_of(o)->vtable); };
  tx::Object car = make(rt, TX_KIND_ENV, "mountain_car");
  tx::Object vehicle = make(rt, TX_KIND_ENV, "vehicle_velocity");
  EXPECT_EQ(env_vt(car)->realtime_start, nullptr);
  EXPECT_EQ(env_vt(car)->realtime_wait, nullptr);
  EXPECT_NE(env_vt(vehicle)->realtime_wait, nullptr);
  EXPECT_FALSE(tx::EnvRef(car).has_realtime());

  // The features each factory declares say the same.
  auto features = [&](const char* name) { return rt.find(name)->features; };
  EXPECT_TRUE(features("greedy").empty());
  EXPECT_EQ(features("epsilon_greedy"), std::vector<std::string>{TX_FEATURE_EXPLORER_EPISODE_END});
  EXPECT_EQ(features("vehicle_velocity"), std::vector<std::string>{TX_FEATURE_ENV_REALTIME});
  EXPECT_EQ(features("c45_tree"), std::vector<std::string>{TX_FEATURE_LEARNER_FEATURE_DROP});
  EXPECT_EQ(features("random_forest"),
            (std::vector<std::string>{TX_FEATURE_LEARNER_ENSEMBLE, TX_FEATURE_LEARNER_FEATURE_DROP}));
  EXPECT_EQ(features("tabular_model"), std::vector<std::string>{TX_FEATURE_MODEL_DISTRIBUTION});
}

// The targeted-exploration extensions (abi.h) are offered only by a class
// that overrides what they stand for, like the optional functions.
TEST(SdkContracts, ExplorationExtensionsOnlyWhenOverridden) {
  Runtime& rt = shared_runtime();
  tx::Object env = make(rt, TX_KIND_ENV, "two_rooms");
  const tx::EnvSpecMirror spec(tx::EnvRef(env).spec());
  auto explorer = [&](const char* name, const char* params = "{}") {
    CreateRequest req;
    req.params_yaml = params;
    req.env = spec.c();
    return rt.create(TX_KIND_EXPLORER, name, req);
  };
  struct Offers {
    bool reward, objectives, observer, view;
  };
  auto offers = [](const tx::Object& o) {
    const tx::ExplorerRef e(o);
    return Offers{e.planning_reward_ext() != nullptr, e.objectives_ext() != nullptr, e.observer_ext() != nullptr,
                  e.model_view_ext() != nullptr};
  };
  auto expect = [&](const char* name, const char* params, Offers want) {
    const Offers got = offers(explorer(name, params));
    EXPECT_EQ(got.reward, want.reward) << name << ": planning reward";
    EXPECT_EQ(got.objectives, want.objectives) << name << ": objectives";
    EXPECT_EQ(got.observer, want.observer) << name << ": observer";
    EXPECT_EQ(got.view, want.view) << name << ": model view";
  };
  expect("greedy", "{}", {false, false, false, false});
  expect("epsilon_greedy", "{}", {false, false, false, false});
  expect("boltzmann", "{}", {false, false, false, false});
  expect("variance_bonus", "{}", {true, false, false, false});
  expect("vanir", "{}", {true, false, false, false});
  expect("texplore_ee", "{v_min: 0}", {false, true, true, false});
  expect("bayesian_dp_like", "{}", {false, false, false, true});
  expect("boss_like", "{}", {false, false, false, true});
  expect("leo", "{}", {false, true, true, false});
  EXPECT_NE(explorer("leo").extension(TX_EXPLORER_EXT_STRATEGIES), nullptr);
  EXPECT_EQ(explorer("vanir").extension(TX_EXPLORER_EXT_STRATEGIES), nullptr);

  // Models: members and the statistics they report.
  tx::Object tabular = make(rt, TX_KIND_MODEL, "tabular_model", "{}", spec.c());
  uint32_t bits = 0;
  EXPECT_EQ(tx::ModelRef(tabular).members(), nullptr);
  EXPECT_TRUE(tx::ModelRef(tabular).stats_provided(bits));
  EXPECT_EQ(bits, TX_STATS_VISITS);
  tx::Object forest = make(rt, TX_KIND_MODEL, "texplore_model", "{}", spec.c());
  EXPECT_NE(tx::ModelRef(forest).members(), nullptr);
  EXPECT_EQ(tx::ModelRef(forest).num_members(), 5u);

  // Planners that apply planning rewards say so.
  for (const char* planner : {"uct_planner", "value_iteration"}) {
    const auto& f = rt.find(planner)->features;
    EXPECT_NE(std::find(f.begin(), f.end(), TX_FEATURE_PLANNER_PLANNING_REWARD), f.end()) << planner;
  }
}

TEST(SdkContracts, InTreePluginsHaveStableIds) {
  for (const auto& p : shared_runtime().plugins()) {
    if (!contains(p.file, "/lib/texplore/plugins/")) continue;  // the built-in set only
    EXPECT_EQ(p.id, std::string("org.texplore.") + texplore::kind_name(p.kind) + "." + p.name) << p.file;
  }
  EXPECT_EQ(shared_runtime().find("mountain_car")->id, "org.texplore.env.mountain_car");
}

// ---- integer widths --------------------------------------------------------

TEST(SdkContracts, IntegerParametersAreReadAsTheirDeclaredWidth) {
  Runtime& rt = shared_runtime();
  CreateRequest req;
  req.inputs = {{"x", 0, 1, false}};
  req.instance_name = "agent.learner";
  // A value beyond the width is refused by the host before create, naming the key.
  req.params_yaml = "{count: 4294967296}";
  tx::Error err = refusal([&] { rt.create(TX_KIND_LEARNER, "fixture_width_misread", req); });
  EXPECT_EQ(err.status(), TX_ERR_PARAMETER) << err.what();
  EXPECT_TRUE(contains(err.what(), "count")) << err.what();
  EXPECT_TRUE(contains(err.what(), "above the maximum 4294967295")) << err.what();
  // Reading it as another width is a plugin bug the SDK refuses.
  req.params_yaml = "{count: 7}";
  err = refusal([&] { rt.create(TX_KIND_LEARNER, "fixture_width_misread", req); });
  EXPECT_EQ(err.status(), TX_ERR_INTERNAL) << err.what();
  EXPECT_TRUE(contains(err.what(), "plugin bug: parameter 'count' is declared as a 32-bit unsigned integer but "
                                   "read as a 32-bit integer"))
      << err.what();
}

TEST(SdkContracts, ASchemaWhoseRangeDoesNotFitItsWidthRefusesTheLibrary) {
  Runtime rt(options());
  const std::string file = TX_BOUNDARY_OUTSIDE_DIR "/tx_fixture_bad_width_schema.so";
  const tx::Error err = refusal([&] { rt.load_file(file); });
  EXPECT_EQ(err.status(), TX_ERR_ABI) << err.what();
  EXPECT_TRUE(contains(err.what(), file)) << err.what();
  EXPECT_TRUE(contains(err.what(), "plugin bug: fixture_bad_width_schema: parameter 'steps' is read as a 32-bit "
                                   "unsigned integer but its range does not fit one"))
      << err.what();
}

// ---- one reader of plugin choices -----------------------------------------

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(TX_BOUNDARY_FIXTURE_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string config_error(const std::string& yaml) {
  try {
    texplore::parse_config(yaml, "choice.yaml");
  } catch (const tx::Error& e) {
    return e.what();
  }
  return "";
}

std::string nested_error(const std::string& learner_yaml) {
  const tx::EnvSpecMirror env = two_action_env();
  try {
    make(shared_runtime(), TX_KIND_MODEL, "fixture_nested_model", "{learner: " + learner_yaml + "}", env.c());
  } catch (const tx::Error& e) {
    return e.what();
  }
  return "";
}

TEST(SdkContracts, TheExperimentFileAndPluginsReadChoicesAlike) {
  const std::string base = "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration, explorer: ";
  // The same refusals, word for word, at the top level and nested in a plugin.
  const std::string top_key = config_error(base + "{name: greedy, parms: {}}}");
  const std::string nested_key = nested_error("{name: c45_tree, parms: {}}");
  const std::string expected_key = "unknown key 'parms' (expected one of: name, params, file)";
  EXPECT_TRUE(contains(top_key, expected_key)) << top_key;
  EXPECT_TRUE(contains(nested_key, expected_key)) << nested_key;
  const std::string expected_form = "expected a plugin name or a map {name, params, file}";
  EXPECT_TRUE(contains(config_error(base + "[greedy]}"), expected_form));
  EXPECT_TRUE(contains(nested_error("[c45_tree]"), expected_form));
  EXPECT_TRUE(contains(config_error(base + "{params: {}}}"), "missing required key 'name'"));
  EXPECT_TRUE(contains(nested_error("{params: {}}"), "missing required key 'name'"));
  EXPECT_TRUE(contains(config_error(base + "{name: greedy, params: 3}}"), "expected a map of parameters"));
  EXPECT_TRUE(contains(nested_error("{name: c45_tree, params: 3}"), "expected a map of parameters"));
  // Both accept every form.
  EXPECT_EQ(nested_error("c45_tree"), "");
  EXPECT_EQ(nested_error("{name: c45_tree}"), "");
  EXPECT_EQ(nested_error("{name: c45_tree, params: {min_examples_to_split: 3}}"), "");
}

TEST(SdkContracts, ANestedChoiceLoadsItsFileRelativeToTheYaml) {
  Runtime rt(options());
  ASSERT_EQ(rt.find("fixture_file_learner"), nullptr) << "must not be on a search path";
  const std::string yaml = write_file(
      "nested_file.yaml",
      "learner:\n  name: fixture_file_learner\n  file: ../boundary-outside/tx_fixture_file_learner.so\n");
  auto tree = texplore::parse_param_text(texplore::read_text_file(yaml, "test file"), yaml);
  const tx::EnvSpecMirror env = two_action_env();
  CreateRequest req;
  req.params = tree;
  req.env = env.c();
  req.instance_name = "agent.model";
  tx::Object model = rt.create(TX_KIND_MODEL, "fixture_nested_model", req);
  ASSERT_NE(rt.find("fixture_file_learner"), nullptr);
  EXPECT_EQ(rt.find("fixture_file_learner")->features, std::vector<std::string>{"com.example.fixture.constant"});

  // A missing file is refused naming the key and the file.
  const std::string bad = write_file("nested_missing.yaml", "learner: {name: x, file: no_such_learner.so}\n");
  req.params = texplore::parse_param_text(texplore::read_text_file(bad, "test file"), bad);
  const tx::Error err = refusal([&] { rt.create(TX_KIND_MODEL, "fixture_nested_model", req); });
  EXPECT_TRUE(contains(err.what(), "learner.file")) << err.what();
  EXPECT_TRUE(contains(err.what(), "no_such_learner.so: no such plugin file")) << err.what();
}

// random_forest passes feature_drop to its members: a 1.1 learner that does
// not declare it is refused up front, naming the key.
TEST(SdkContracts, AForestRefusesAMemberWithoutFeatureDrop) {
  Runtime rt(options());
  rt.load_file(TX_BOUNDARY_OUTSIDE_DIR "/tx_fixture_file_learner.so");
  CreateRequest req;
  req.inputs = {{"x", 0, 3, true}};
  req.instance_name = "agent.model.params.learner";
  req.params_yaml = "{tree: fixture_file_learner}";
  const tx::Error err = refusal([&] { rt.create(TX_KIND_LEARNER, "random_forest", req); });
  EXPECT_EQ(err.status(), TX_ERR_PARAMETER) << err.what();
  EXPECT_TRUE(contains(err.what(), "tree")) << err.what();
  EXPECT_TRUE(contains(err.what(), "learner 'fixture_file_learner' does not accept feature_drop")) << err.what();
}

// ---- planning budgets ------------------------------------------------------

TEST(SdkContracts, APlanningCallEndsWhenItsStopConditionIsSet) {
  const tx::EnvSpecMirror env = two_action_env();
  tx::Object model = make(shared_runtime(), TX_KIND_MODEL, "tabular_model", "{}", env.c());
  tx::Object planner = make(shared_runtime(), TX_KIND_PLANNER, "fixture_throwing_planner", "{}", env.c());
  std::atomic<bool> stop{true};
  tx::Rng rng(1);
  const double s[1] = {0};
  // Neither a rollout cap nor a deadline: only the stop condition ends it.
  EXPECT_EQ(tx::PlannerRef(planner).plan(model.c(), nullptr, s, nullptr, 0, 0, 0, rng, &stop), 0u);
  const tx::Error err = refusal([&] { tx::PlannerRef(planner).plan(model.c(), nullptr, s, nullptr, 0, 0, 0, rng); });
  EXPECT_EQ(err.status(), TX_ERR_INVALID_ARGUMENT) << err.what();
  EXPECT_TRUE(contains(err.what(), "sets no limit")) << err.what();
  // UCT honours it too.
  tx::Object uct = make(shared_runtime(), TX_KIND_PLANNER, "uct_planner", "{}", env.c());
  EXPECT_EQ(tx::PlannerRef(uct).plan(model.c(), nullptr, s, nullptr, 0, 0, 0, rng, &stop), 0u);
}

}  // namespace
