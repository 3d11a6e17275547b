// C++ value types mirrored across the ABI: environment specs, features and
// experiences, with conversions to and from their C forms.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "texplore/abi.h"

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

struct ModelStats {
  uint32_t members = 1;
  double variance = 0, disagreement = 0, novelty = 0, visits = 0;
};

// Element i of a C array of growable structs with an explicit stride.
template <class T>
const T* strided(const T* base, uint32_t stride, uint32_t i) {
  return reinterpret_cast<const T*>(reinterpret_cast<const char*>(base) +
                                    static_cast<size_t>(stride) * i);
}

inline std::vector<Feature> features_from_c(const tx_feature_spec* f, uint32_t n,
                                            uint32_t stride) {
  std::vector<Feature> out;
  for (uint32_t i = 0; i < n; ++i) {
    const tx_feature_spec* e = strided(f, stride ? stride : sizeof(tx_feature_spec), i);
    out.push_back({e->name ? e->name : "", e->min, e->max, e->is_integer != 0});
  }
  return out;
}

inline EnvSpec spec_from_c(const tx_env_spec* c) {
  EnvSpec s;
  if (!c) return s;
  s.name = c->name ? c->name : "";
  s.features = features_from_c(c->features, c->num_features, c->feature_stride);
  for (uint32_t i = 0; i < c->num_actions; ++i) s.actions.emplace_back(c->action_names[i]);
  s.reward_min = c->reward_min;
  s.reward_max = c->reward_max;
  s.discount = c->discount;
  s.episodic = c->episodic != 0;
  s.max_steps = c->max_steps;
  s.action_rate_hz = c->action_rate_hz;
  s.has_realtime = c->has_realtime != 0;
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
    features_.clear();
    for (const auto& f : spec_.features) {
      tx_feature_spec c{};
      c.struct_size = sizeof(c);
      c.name = f.name.c_str();
      c.min = f.min;
      c.max = f.max;
      c.is_integer = f.is_integer ? 1 : 0;
      features_.push_back(c);
    }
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
  e.state.assign(c.state, c.state + num_features);
  if (c.history && c.history_length)
    e.history.assign(c.history, c.history + c.history_length);
  e.action = c.action;
  e.next_state.assign(c.next_state, c.next_state + num_features);
  e.reward = c.reward;
  e.terminal = c.terminal != 0;
  return e;
}

inline std::vector<tx_experience> experiences_to_c(const std::vector<Experience>& v) {
  std::vector<tx_experience> out;
  out.reserve(v.size());
  for (const auto& e : v) out.push_back(experience_to_c(e));
  return out;
}

}  // namespace tx
