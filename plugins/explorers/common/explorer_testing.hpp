// Test-only helpers for the explorer plugin tests (NOT for plugin code: it
// includes the core runtime). Creates explorers, and the models they read,
// through texplore::Runtime and the real ABI for a small crafted
// environment, exactly as the host does.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace txexplorer_test {

// A grid of integer features x, y in [0, 4] (named as given), one action per
// name, one-step rewards in [reward_min, reward_max], discount 0.9.
inline tx::EnvSpec grid_spec(const std::vector<std::string>& actions = {"east", "north"}, double reward_min = -1,
                             double reward_max = 0, std::vector<tx::Feature> features = {{"x", 0, 4, true},
                                                                                        {"y", 0, 4, true}}) {
  tx::EnvSpec s;
  s.name = "grid";
  s.features = std::move(features);
  s.actions = actions;
  s.reward_min = reward_min;
  s.reward_max = reward_max;
  s.discount = 0.9;
  return s;
}

// Objects made for one spec, which outlives them. Models are named
// agent.model, everything else agent.explorer, in messages.
struct Crafted {
  tx::EnvSpecMirror spec;
  explicit Crafted(const tx::EnvSpec& s = grid_spec()) : spec(s) {}
  tx::Object create(tx_kind kind, const std::string& name, const std::string& yaml = "{}",
                    uint64_t seed = 1) const {
    texplore::CreateRequest req;
    req.params_yaml = yaml;
    req.seed = seed;
    req.env = spec.c();
    req.instance_name = kind == TX_KIND_MODEL ? "agent.model" : "agent.explorer";
    return texplore::conformance::runtime().create(kind, name, req);
  }
  tx::Object explorer(const std::string& name, const std::string& yaml = "{}", uint64_t seed = 1) const {
    return create(TX_KIND_EXPLORER, name, yaml, seed);
  }
};

// A simulated step from state -> next with the model's reward and, when
// given, statistics (which must outlive the step).
inline tx::PlanningStep step_of(const double* state, const double* next, double reward,
                                const tx::ModelStats* stats, uint32_t action = 0) {
  tx::PlanningStep step;
  step.state = state;
  step.next_state = next;
  step.action = action;
  step.reward = reward;
  step.stats = stats;
  return step;
}

}  // namespace txexplorer_test
