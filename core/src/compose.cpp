#include <cstdlib>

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
    // Parameter and unknown-plugin errors already start with file:line:col.
    if (e.status() == TX_ERR_PARAMETER || e.status() == TX_ERR_NOT_FOUND) throw;
    throw tx::Error(e.status(), choice.location + ": " + e.what());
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
  a.planner = create_part(rt, TX_KIND_PLANNER, config.planner, tx::derive_seed(seed, 3), spec, config.history);
  a.explorer = create_part(rt, TX_KIND_EXPLORER, config.explorer, tx::derive_seed(seed, 4), spec, config.history);
  return a;
}

}  // namespace texplore
