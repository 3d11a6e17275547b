// C++ value types mirrored across the ABI: environment specs, features and
// experiences, with conversions to and from their C forms.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "texplore/abi.h"
#include "texplore/sdk/error.hpp"

namespace tx {

struct Feature {
  std::string name;
  double min = 0, max = 0;
  bool is_integer = false;
};

struct EnvSpec {
  std::string name;
  std::vector<Feature> features;
  std::vector<std::string> actions;
  double reward_min = 0, reward_max = 0;
  double discount = 0.99;
  bool episodic = true;
  uint32_t max_steps = 0;
  double action_rate_hz = 0;
  bool has_realtime = false;

  uint32_t num_features() const { return static_cast<uint32_t>(features.size()); }
  uint32_t num_actions() const { return static_cast<uint32_t>(actions.size()); }
};

struct StepResult {
  double reward = 0;
  bool terminated = false;
  bool truncated = false;
};

struct Experience {
  std::vector<double> state;
  std::vector<uint32_t> history;  // most recent first
  uint32_t action = 0;
  std::vector<double> next_state;
  double reward = 0;
  bool terminal = false;
};

// The first number of `e` that is not finite, named for a message (e.g.
// "next_state[1] ('Y') = nan"), or "" when every number is finite. Models
// check what they learn from with it, so that a NaN an environment produced
// is reported as the environment's, not as a learner's failure.
inline std::string non_finite_part(const Experience& e, const EnvSpec& spec) {
  auto named = [&](const char* what, size_t i, double v) {
    std::string s = std::string(what) + "[" + std::to_string(i) + "]";
    if (i < spec.features.size()) s += " ('" + spec.features[i].name + "')";
    return s + " = " + std::to_string(v);
  };
  for (size_t i = 0; i < e.state.size(); ++i)
    if (!std::isfinite(e.state[i])) return named("state", i, e.state[i]);
  for (size_t i = 0; i < e.next_state.size(); ++i)
    if (!std::isfinite(e.next_state[i])) return named("next_state", i, e.next_state[i]);
  if (!std::isfinite(e.reward)) return "reward = " + std::to_string(e.reward);
  return "";
}

// A model's update() input check: throws InvalidArgument naming the model
// (`who`), the experience, the env and the first number that is not finite,
// so that every model words it alike and blames the environment:
// "model: update: experience 3 (from env 'taxi') has a non-finite reward = nan".
inline void check_finite_experiences(const std::vector<Experience>& experiences, const EnvSpec& spec,
                                     const std::string& who) {
  for (size_t i = 0; i < experiences.size(); ++i) {
    const std::string bad = non_finite_part(experiences[i], spec);
    if (!bad.empty())
      throw InvalidArgument(who + ": update: experience " + std::to_string(i) + " (from env '" + spec.name +
                            "') has a non-finite " + bad);
  }
}

// A learner's update() input check: `count` examples, row-major `inputs`
// (count x num_inputs) and `outputs`; throws InvalidArgument naming the first
// number that is not finite (or a null array), so that every learner words
// it alike: "update: input 2 of example 7 is not finite".
inline void check_finite_examples(const double* inputs, const double* outputs, uint32_t count, uint32_t num_inputs) {
  if (count > 0 && (outputs == nullptr || (num_inputs > 0 && inputs == nullptr)))
    throw InvalidArgument("update: null input or output array");
  for (uint32_t e = 0; e < count; ++e) {
    if (!std::isfinite(outputs[e]))
      throw InvalidArgument("update: output of example " + std::to_string(e) + " is not finite");
    for (uint32_t j = 0; j < num_inputs; ++j)
      if (!std::isfinite(inputs[static_cast<size_t>(e) * num_inputs + j]))
        throw InvalidArgument("update: input " + std::to_string(j) + " of example " + std::to_string(e) +
                              " is not finite");
  }
}

struct ModelStats {
  uint32_t members = 1;
  double variance = 0, disagreement = 0, novelty = 0, visits = 0;
};

// One simulated step a planner asks an explorer to reward (tx_planning_step).
struct PlanningStep {
  const double* state = nullptr;
  const uint32_t* history = nullptr;  // most recent first
  uint32_t history_length = 0;
  uint32_t action = 0;
  const double* next_state = nullptr;
  double reward = 0;  // the model's (task) reward
  bool terminal = false;
  const ModelStats* stats = nullptr;  // null unless the explorer asked for statistics
};

// The reward a planner plans on for a step: task_weight * reward + intrinsic.
struct PlanningReward {
  double task_weight = 1;
  double intrinsic = 0;
  bool ends = false;  // the simulated trajectory ends after this step (abi.h)
  double of(double task_reward) const { return task_weight * task_reward + intrinsic; }
};

// "variance, disagreement" for TX_STATS_* bits, in messages.
inline std::string stats_names(uint32_t bits) {
  std::string out;
  const std::pair<uint32_t, const char*> names[] = {{TX_STATS_VARIANCE, "variance"},
                                                    {TX_STATS_DISAGREEMENT, "disagreement"},
                                                    {TX_STATS_NOVELTY, "novelty"},
                                                    {TX_STATS_VISITS, "visits"}};
  for (const auto& [bit, name] : names)
    if (bits & bit) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

// "env", "learner", ...: a kind as users read it ("unknown" for a kind from
// a newer ABI).
inline const char* kind_name(uint32_t kind) {
  switch (kind) {
    case TX_KIND_ENV: return "env";
    case TX_KIND_LEARNER: return "learner";
    case TX_KIND_MODEL: return "model";
    case TX_KIND_PLANNER: return "planner";
    case TX_KIND_EXPLORER: return "explorer";
  }
  return "unknown";
}

// The C form of features (pointing into `features`, which must outlive it).
inline std::vector<tx_feature_spec> features_to_c(const std::vector<Feature>& features) {
  std::vector<tx_feature_spec> out;
  out.reserve(features.size());
  for (const auto& f : features) {
    tx_feature_spec c{};
    c.struct_size = sizeof(c);
    c.name = f.name.c_str();
    c.min = f.min;
    c.max = f.max;
    c.is_integer = f.is_integer ? 1 : 0;
    out.push_back(c);
  }
  return out;
}

// Element i of a C array of growable structs with an explicit stride.
template <class T>
const T* strided(const T* base, uint32_t stride, uint32_t i) {
  return reinterpret_cast<const T*>(reinterpret_cast<const char*>(base) +
                                    static_cast<size_t>(stride) * i);
}

// Readers of structs another side filled: a field beyond the writer's
// struct_size keeps its default (the ABI's growth rule).
#define TX_SPEC_FIELD(ptr, type, field, fallback) \
  (((ptr)->struct_size >= offsetof(type, field) + sizeof(((type*)0)->field)) ? (ptr)->field : (fallback))

inline Feature feature_from_c(const tx_feature_spec& c) {
  Feature f;
  const char* name = TX_SPEC_FIELD(&c, tx_feature_spec, name, nullptr);
  f.name = name ? name : "";
  f.min = TX_SPEC_FIELD(&c, tx_feature_spec, min, 0.0);
  f.max = TX_SPEC_FIELD(&c, tx_feature_spec, max, 0.0);
  f.is_integer = TX_SPEC_FIELD(&c, tx_feature_spec, is_integer, uint8_t{0}) != 0;
  return f;
}

inline std::vector<Feature> features_from_c(const tx_feature_spec* f, uint32_t n,
                                            uint32_t stride) {
  std::vector<Feature> out;
  if (!f) return out;
  out.reserve(n);
  for (uint32_t i = 0; i < n; ++i)
    out.push_back(feature_from_c(*strided(f, stride ? stride : sizeof(tx_feature_spec), i)));
  return out;
}

inline EnvSpec spec_from_c(const tx_env_spec* c) {
  EnvSpec s;
  if (!c) return s;
  const char* name = TX_SPEC_FIELD(c, tx_env_spec, name, nullptr);
  s.name = name ? name : "";
  const uint32_t nf = TX_SPEC_FIELD(c, tx_env_spec, num_features, 0u);
  const tx_feature_spec* features = TX_SPEC_FIELD(c, tx_env_spec, features, nullptr);
  const uint32_t stride = TX_SPEC_FIELD(c, tx_env_spec, feature_stride, 0u);
  s.features = features_from_c(features, nf, stride);
  const uint32_t na = TX_SPEC_FIELD(c, tx_env_spec, num_actions, 0u);
  const char* const* names = TX_SPEC_FIELD(c, tx_env_spec, action_names, nullptr);
  for (uint32_t i = 0; i < na; ++i)
    s.actions.emplace_back(names && names[i] ? names[i] : "action" + std::to_string(i));
  s.reward_min = TX_SPEC_FIELD(c, tx_env_spec, reward_min, 0.0);
  s.reward_max = TX_SPEC_FIELD(c, tx_env_spec, reward_max, 0.0);
  s.discount = TX_SPEC_FIELD(c, tx_env_spec, discount, 0.99);
  s.episodic = TX_SPEC_FIELD(c, tx_env_spec, episodic, uint8_t{1}) != 0;
  s.max_steps = TX_SPEC_FIELD(c, tx_env_spec, max_steps, 0u);
  s.action_rate_hz = TX_SPEC_FIELD(c, tx_env_spec, action_rate_hz, 0.0);
  s.has_realtime = TX_SPEC_FIELD(c, tx_env_spec, has_realtime, uint8_t{0}) != 0;
  return s;
}

// Owns the C mirror of an EnvSpec (the strings and arrays it points into).
class EnvSpecMirror {
 public:
  EnvSpecMirror() = default;
  explicit EnvSpecMirror(const EnvSpec& s) { assign(s); }
  EnvSpecMirror(const EnvSpecMirror& o) { assign(o.spec_); }
  EnvSpecMirror& operator=(const EnvSpecMirror& o) {
    if (this != &o) assign(o.spec_);
    return *this;
  }
  void assign(const EnvSpec& s) {
    spec_ = s;
    features_ = features_to_c(spec_.features);
    names_.clear();
    for (const auto& a : spec_.actions) names_.push_back(a.c_str());
    c_ = tx_env_spec{};
    c_.struct_size = sizeof(c_);
    c_.name = spec_.name.c_str();
    c_.num_features = spec_.num_features();
    c_.features = features_.data();
    c_.feature_stride = sizeof(tx_feature_spec);
    c_.num_actions = spec_.num_actions();
    c_.action_names = names_.data();
    c_.reward_min = spec_.reward_min;
    c_.reward_max = spec_.reward_max;
    c_.discount = spec_.discount;
    c_.episodic = spec_.episodic ? 1 : 0;
    c_.max_steps = spec_.max_steps;
    c_.action_rate_hz = spec_.action_rate_hz;
    c_.has_realtime = spec_.has_realtime ? 1 : 0;
  }
  const tx_env_spec* c() const { return &c_; }
  const EnvSpec& spec() const { return spec_; }

 private:
  EnvSpec spec_;
  std::vector<tx_feature_spec> features_;
  std::vector<const char*> names_;
  tx_env_spec c_{};
};

inline tx_experience experience_to_c(const Experience& e) {
  tx_experience c{};
  c.struct_size = sizeof(c);
  c.state = e.state.data();
  c.history = e.history.data();
  c.history_length = static_cast<uint32_t>(e.history.size());
  c.action = e.action;
  c.next_state = e.next_state.data();
  c.reward = e.reward;
  c.terminal = e.terminal ? 1 : 0;
  return c;
}

inline Experience experience_from_c(const tx_experience& c, uint32_t num_features) {
  Experience e;
  const double* state = TX_SPEC_FIELD(&c, tx_experience, state, nullptr);
  const double* next = TX_SPEC_FIELD(&c, tx_experience, next_state, nullptr);
  if (state) e.state.assign(state, state + num_features);
  const uint32_t* history = TX_SPEC_FIELD(&c, tx_experience, history, nullptr);
  const uint32_t hl = TX_SPEC_FIELD(&c, tx_experience, history_length, 0u);
  if (history && hl) e.history.assign(history, history + hl);
  e.action = TX_SPEC_FIELD(&c, tx_experience, action, 0u);
  if (next) e.next_state.assign(next, next + num_features);
  e.reward = TX_SPEC_FIELD(&c, tx_experience, reward, 0.0);
  e.terminal = TX_SPEC_FIELD(&c, tx_experience, terminal, uint8_t{0}) != 0;
  return e;
}

inline std::vector<tx_experience> experiences_to_c(const std::vector<Experience>& v) {
  std::vector<tx_experience> out;
  out.reserve(v.size());
  for (const auto& e : v) out.push_back(experience_to_c(e));
  return out;
}

}  // namespace tx
