#include <algorithm>
#include <cstdlib>

#include "model_probability.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/rng.hpp"

namespace texplore {

void load_config_plugins(Runtime& runtime, const Config& config) {
  for (const auto& dir : config.plugin_paths) runtime.add_search_path(dir);
  for (const auto& f : config.plugin_files) {
    try {
      runtime.load_file(f);
    } catch (const tx::Error& e) {
      throw tx::Error(e.status(), config.file + ": plugins.files: " + e.what());
    }
  }
  for (const PluginChoice* p : {&config.env, &config.model, &config.planner, &config.explorer}) {
    if (p->file.empty()) continue;
    try {
      runtime.load_file(p->file);
    } catch (const tx::Error& e) {
      throw tx::Error(e.status(), p->location + ": " + p->path + ".file: " + e.what());
    }
  }
}

uint64_t trial_seed(const Config& config, uint32_t trial) {
  return tx::derive_seed(config.experiment.seed, trial);
}

uint64_t episode_seed(uint64_t trial_seed, uint32_t episode) { return tx::derive_seed(trial_seed, 1000 + episode); }

namespace {

// What the explorer asks of the rest of the agent (abi.h's targeted
// exploration extensions), checked against what the model offers.
struct ExplorerNeeds {
  uint32_t objectives = 1;
  bool shapes_rewards = false;  // a planning reward or several objectives
  tx::EnvSpec planning_spec;    // the env's, or members x actions
};

std::string explorer_named(const Config& c) {
  return c.explorer.location + ": " + c.explorer.path + ": explorer '" + c.explorer.name + "'";
}
std::string model_named(const Config& c) { return "model '" + c.model.name + "' (" + c.model.path + ")"; }

ExplorerNeeds check_explorer_needs(const Config& config, const Agent& a) {
  ExplorerNeeds needs;
  needs.planning_spec = a.spec;
  const tx::ExplorerRef explorer(a.explorer);
  const tx::ModelRef model(a.model);
  uint32_t stats = 0;
  if (const auto* objectives = explorer.objectives_ext()) {
    needs.objectives = explorer.num_objectives();
    if (needs.objectives == 0)
      throw tx::Error(TX_ERR_INTERNAL, explorer_named(config) + " declares 0 objectives");
    for (uint32_t j = 0; j < needs.objectives; ++j) stats |= objectives->stats_needed(a.explorer.c()->instance, j);
    needs.shapes_rewards = true;
  } else if (const auto* reward = explorer.planning_reward_ext()) {
    stats = reward->stats_needed(a.explorer.c()->instance);
    needs.shapes_rewards = true;
  }
  if (stats != 0) {
    uint32_t provided = 0;
    if (!model.stats_provided(provided))
      throw tx::ParameterError(explorer_named(config) + " plans with the model's " + tx::stats_names(stats) +
                               " statistics, and " + model_named(config) +
                               " does not say which statistics it reports (it offers no " TX_MODEL_EXT_STATS ")");
    const uint32_t missing = stats & ~provided;
    if (missing != 0)
      throw tx::ParameterError(explorer_named(config) + " plans with the model's " + tx::stats_names(missing) +
                               " statistics, which " + model_named(config) + " does not report (it reports: " +
                               (provided ? tx::stats_names(provided) : std::string("none")) + ")");
  }
  if (explorer.wants_prediction_errors() && !detail::answers_next_state_probability(model))
    throw tx::ParameterError(explorer_named(config) + " is told the model's prediction error on every experience, and " +
                             model_named(config) + " offers neither next-state probabilities (" +
                             TX_MODEL_EXT_PROBABILITY ") nor its full distribution to measure it with");
  const uint32_t view = explorer.view_kind();
  if (view != TX_MODEL_VIEW_AGGREGATE) {
    if (view != TX_MODEL_VIEW_MEMBER && view != TX_MODEL_VIEW_OPTIMISTIC)
      throw tx::Error(TX_ERR_INTERNAL, explorer_named(config) + " asks for model view " + std::to_string(view) +
                                           ", unknown to this host");
    if (!model.members())
      throw tx::ParameterError(explorer_named(config) + " plans on " +
                               (view == TX_MODEL_VIEW_MEMBER ? "one member of the model at a time"
                                                             : "every member of the model as its own actions") +
                               ", and " + model_named(config) + " has no members (it offers no " TX_MODEL_EXT_MEMBERS
                               ")");
    if (view == TX_MODEL_VIEW_OPTIMISTIC) {
      const uint32_t m = model.num_members();
      tx::EnvSpec& p = needs.planning_spec;
      p.actions.clear();
      for (uint32_t i = 0; i < m; ++i)
        for (const auto& name : a.spec.actions) p.actions.push_back(name + "@" + std::to_string(i));
    }
  }
  return needs;
}

void check_planner_applies_rewards(Session& rt, const Config& config) {
  tx::FactoryView planner;
  if (!tx::Host(rt.host()).find_plugin(config.planner.name, planner)) return;
  if (!planner.has(TX_FEATURE_PLANNER_PLANNING_REWARD))
    throw tx::ParameterError(config.planner.location + ": " + config.planner.path + ": planner '" +
                             config.planner.name + "' does not apply an explorer's planning reward (it does not " +
                             "declare " TX_FEATURE_PLANNER_PLANNING_REWARD "), which explorer '" +
                             config.explorer.name + "' (" + config.explorer.path + ") plans with");
}

// experiment.model_accuracy scores the model against the env's true model.
void check_model_accuracy_applies(const Config& config, const Agent& a) {
  const std::string where = config.experiment.accuracy_location + ": experiment.model_accuracy: ";
  if (!tx::EnvRef(a.env).true_model())
    throw tx::ParameterError(where + "env '" + config.env.name + "' offers no true model to score against (" +
                             TX_ENV_EXT_TRUE_MODEL ")");
  const tx::ModelRef model(a.model);
  if (!detail::answers_next_state_probability(model))
    throw tx::ParameterError(where + model_named(config) + " offers neither next-state probabilities (" +
                             TX_MODEL_EXT_PROBABILITY ") nor its full distribution");
}

// experiment.record_actions names actions of the env.
void check_recorded_actions_exist(const Config& config, const Agent& a) {
  const auto& x = config.experiment;
  for (size_t i = 0; i < x.record_actions.size(); ++i) {
    const auto& names = a.spec.actions;
    if (std::find(names.begin(), names.end(), x.record_actions[i]) != names.end()) continue;
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    const std::string where = i < x.record_actions_locations.size() ? x.record_actions_locations[i] + ": " : "";
    throw tx::ParameterError(where + "experiment.record_actions[" + std::to_string(i) + "]: env '" + config.env.name +
                             "' has no action '" + x.record_actions[i] + "' (its actions: " + known + ")");
  }
}

tx::Object create_part(Session& rt, tx_kind kind, const PluginChoice& choice, uint64_t seed,
                       const tx_env_spec* env, uint32_t history) {
  CreateRequest req;
  req.params = choice.params;
  req.seed = seed;
  req.instance_name = choice.path;
  req.env = env;
  req.history_length = history;
  try {
    return rt.create(kind, choice.name, req);
  } catch (const tx::Error& e) {
    // Parameter and unknown-plugin errors usually start with file:line:col;
    // one from a plugin a plugin creates by a bare name (a DECORATE member)
    // may not, and then gets this choice's location.
    const std::string what = e.what();
    const size_t line = choice.location.rfind(':', choice.location.rfind(':') - 1);
    const std::string file = line == std::string::npos ? "" : choice.location.substr(0, line);
    const bool located = !file.empty() && what.rfind(file + ":", 0) == 0;
    if ((e.status() == TX_ERR_PARAMETER || e.status() == TX_ERR_NOT_FOUND) && (located || file.empty())) throw;
    throw tx::Error(e.status(), choice.location + ": " + what);
  }
}
}  // namespace

Agent compose(Runtime& rt, const Config& config, uint64_t seed) {
  return compose(rt.default_session(), config, seed);
}

tx::Object compose_env(Session& rt, const Config& config, uint64_t seed) {
  return create_part(rt, TX_KIND_ENV, config.env, tx::derive_seed(seed, 1), nullptr, 0);
}

Agent compose(Session& rt, const Config& config, uint64_t seed) {
  Agent a;
  a.env = compose_env(rt, config, seed);
  a.spec = tx::EnvRef(a.env).spec();
  a.spec_c.assign(a.spec);
  const tx_env_spec* spec = a.spec_c.c();
  a.model = create_part(rt, TX_KIND_MODEL, config.model, tx::derive_seed(seed, 2), spec, config.history);
  // The explorer before the planners: what it asks for decides how many
  // planners there are and over which actions they plan.
  a.explorer = create_part(rt, TX_KIND_EXPLORER, config.explorer, tx::derive_seed(seed, 4), spec, config.history);
  const ExplorerNeeds needs = check_explorer_needs(config, a);
  a.planning_spec_c.assign(needs.planning_spec);
  const tx_env_spec* planning = a.planning_spec_c.c();
  const uint64_t planner_seed = tx::derive_seed(seed, 3);
  a.planner = create_part(rt, TX_KIND_PLANNER, config.planner, planner_seed, planning, config.history);
  for (uint32_t j = 1; j < needs.objectives; ++j)
    a.objective_planners.push_back(
        create_part(rt, TX_KIND_PLANNER, config.planner, tx::derive_seed(planner_seed, j), planning, config.history));
  if (needs.shapes_rewards) check_planner_applies_rewards(rt, config);
  if (config.experiment.accuracy_every) check_model_accuracy_applies(config, a);
  check_recorded_actions_exist(config, a);
  return a;
}

}  // namespace texplore
