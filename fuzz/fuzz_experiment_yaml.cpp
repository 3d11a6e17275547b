// libFuzzer target: any text as an experiment file. It becomes a parameter
// tree (yaml_limits bound it), the sweep expands it into runs, each run is
// validated into a Config, and the resolved configuration written for a run
// must read back to the same configuration (texplore run and --resume rely on
// it). tx::Error is the only answer allowed for bad input; anything else --
// another exception, a crash, a sanitizer report, a leak, a hang, or a
// resolved configuration that does not read back -- is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "texplore/core/config.hpp"
#include "texplore/core/param_tree.hpp"
#include "texplore/core/sweep.hpp"
#include "texplore/sdk/error.hpp"

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_experiment_yaml: %s\n", what.c_str());
  std::abort();
}

// Same values, kinds and keys; locations and paths may differ.
bool same_tree(const texplore::ParamNode* a, const texplore::ParamNode* b) {
  if (!a || !b) return a == b;
  if (a->type != b->type || a->scalar != b->scalar || a->keys != b->keys || a->items.size() != b->items.size())
    return false;
  for (size_t i = 0; i < a->items.size(); ++i)
    if (!same_tree(a->items[i].get(), b->items[i].get())) return false;
  return true;
}

bool same_choice(const texplore::PluginChoice& a, const texplore::PluginChoice& b) {
  // Parameters left out are an empty map once resolved.
  const bool a_empty = !a.params || a.params->type == TX_NODE_NULL ||
                       (a.params->type == TX_NODE_MAP && a.params->items.empty());
  const bool b_empty = !b.params || b.params->type == TX_NODE_NULL ||
                       (b.params->type == TX_NODE_MAP && b.params->items.empty());
  return a.name == b.name && (a_empty ? b_empty : same_tree(a.params.get(), b.params.get()));
}

// Round trips are checked on the first runs only: a sweep may have 10000.
constexpr size_t kRunsRoundTripped = 4;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  texplore::SweepPlan plan;
  try {
    plan = texplore::parse_sweep(text, "fuzz.yaml");
  } catch (const tx::Error&) {
    return 0;
  }
  for (size_t i = 0; i < plan.runs.size() && i < kRunsRoundTripped; ++i) {
    const texplore::Config& config = plan.runs[i].config;
    const std::string resolved = texplore::resolved_config_yaml(config, nullptr);
    texplore::Config back;
    try {
      back = texplore::parse_config(resolved, "config.resolved.yaml");
    } catch (const tx::Error& e) {
      finding(std::string("the resolved configuration does not read back: ") + e.what() + "\n" + resolved);
    }
    if (texplore::resolved_config_yaml(back, nullptr) != resolved)
      finding("the resolved configuration reads back differently:\n" + resolved);
    if (!same_choice(config.env, back.env) || !same_choice(config.model, back.model) ||
        !same_choice(config.planner, back.planner) || !same_choice(config.explorer, back.explorer))
      finding("a plugin's parameters read back differently:\n" + resolved);
  }
  return 0;
}
