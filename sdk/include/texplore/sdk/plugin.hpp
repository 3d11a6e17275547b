// The plugin author's side: a base class per kind, the context a plugin's
// constructor receives, and the adapters that turn a C++ class into the C
// vtables of abi.h. Every exception is caught at the boundary and becomes a
// status plus message; a plugin author never writes C.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "texplore/abi.h"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/handles.hpp"
#include "texplore/sdk/params.hpp"
#include "texplore/sdk/rng.hpp"
#include "texplore/sdk/spec.hpp"

namespace tx {

// What `texplore plugins` and `texplore describe` show about a plugin.
struct Info {
  std::string name;
  std::string version;
  std::string description;
  std::vector<ParamDef> params;
};

// Everything a plugin's constructor receives.
class Context {
 public:
  Context(const tx_create_args* args, const std::vector<ParamDef>* schema)
      : args_(args),
        host_(args ? args->host : nullptr),
        params_(host_.params_api(), args ? args->params : nullptr, schema) {
    if (args && args->env) env_ = spec_from_c(args->env), has_env_ = true;
    if (args && args->inputs)
      inputs_ = features_from_c(args->inputs, args->num_inputs, args->input_stride);
    else if (args)
      inputs_.resize(args->num_inputs);
  }

  const Params& params() const { return params_; }
  const Host& host() const { return host_; }
  uint64_t seed() const { return args_ ? args_->seed : 0; }
  std::string instance_name() const {
    return args_ && args_->instance_name ? args_->instance_name : "";
  }
  // Models, planners and explorers: the environment they will act in.
  bool has_env() const { return has_env_; }
  const EnvSpec& env() const {
    if (!has_env_) throw StateError(instance_name() + ": created without an environment spec");
    return env_;
  }
  const tx_env_spec* env_c() const { return args_ ? args_->env : nullptr; }
  uint32_t history_length() const { return args_ ? args_->history_length : 0; }
  // Learners: the inputs they will be trained on.
  const std::vector<Feature>& inputs() const { return inputs_; }
  uint32_t num_inputs() const { return static_cast<uint32_t>(inputs_.size()); }

  // Creates a learner chosen by parameter `key`, written either as a plugin
  // name (`learner: c45_tree`) or as a map (`learner: {name: m5_tree,
  // params: {...}}`). `overrides` are "key=value" pairs applied on top.
  Object create_learner(const std::string& key, const std::vector<Feature>& inputs, uint64_t seed,
                        const std::vector<std::string>& overrides = {}) const {
    return create_plugin(TX_KIND_LEARNER, key, seed, inputs, overrides);
  }

  // Creates an object of any kind chosen by parameter `key` (same forms as
  // create_learner), e.g. the environment a wrapper environment wraps. Models,
  // planners and explorers receive this object's env spec and history length.
  Object create_plugin(tx_kind kind, const std::string& key, uint64_t seed,
                       const std::vector<Feature>& inputs = {},
                       const std::vector<std::string>& overrides = {}) const {
    std::string name;
    const tx_param_node* child_params = nullptr;
    const tx_params_api* api = host_.params_api();
    const tx_param_node* n = params_.node(key);
    if (n == nullptr || api->type(n) == TX_NODE_NULL) {
      name = params_.get_string(key);  // the schema default
    } else if (api->type(n) == TX_NODE_SCALAR) {
      name = api->scalar(n);
    } else if (api->type(n) == TX_NODE_MAP) {
      const tx_param_node* nn = api->get(n, "name");
      if (!nn || api->type(nn) != TX_NODE_SCALAR) params_.fail(key, "expected a map with a 'name' key");
      name = api->scalar(nn);
      for (size_t i = 0; i < api->size(n); ++i) {
        const std::string k = api->key_at(n, i);
        if (k != "name" && k != "params")
          params_.fail(key, "unknown key '" + k + "' (expected name, params)");
      }
      child_params = api->get(n, "params");
    } else {
      params_.fail(key, "expected a plugin name or a map {name, params}");
    }
    std::vector<tx_feature_spec> c_inputs;
    for (const auto& f : inputs) {
      tx_feature_spec c{};
      c.struct_size = sizeof(c);
      c.name = f.name.c_str();
      c.min = f.min;
      c.max = f.max;
      c.is_integer = f.is_integer;
      c_inputs.push_back(c);
    }
    std::vector<const char*> ov;
    for (const auto& o : overrides) ov.push_back(o.c_str());
    const std::string instance = instance_name() + "." + key;
    tx_create_args a{};
    a.struct_size = sizeof(a);
    a.host = host_.c();
    a.params = child_params;
    a.seed = seed;
    a.instance_name = instance.c_str();
    a.env = kind == TX_KIND_ENV ? nullptr : env_c();
    a.history_length = history_length();
    a.num_inputs = static_cast<uint32_t>(c_inputs.size());
    a.inputs = c_inputs.data();
    a.input_stride = sizeof(tx_feature_spec);
    a.overrides = ov.data();
    a.num_overrides = static_cast<uint32_t>(ov.size());
    try {
      return host_.create(kind, name, a);
    } catch (const Error& e) {
      // Parameter errors already name their YAML location and path.
      if (e.status() == TX_ERR_PARAMETER) throw;
      throw Error(e.status(), params_.where(key) + ": " + e.what());
    }
  }

 private:
  const tx_create_args* args_;
  Host host_;
  Params params_;
  bool has_env_ = false;
  EnvSpec env_;
  std::vector<Feature> inputs_;
};

// ---------------------------------------------------------------- bases --

class Env {
 public:
  virtual ~Env() = default;
  virtual std::unique_ptr<Env> clone() const = 0;
  // Must not change over the object's lifetime.
  virtual EnvSpec spec() const = 0;
  virtual void reset(uint64_t seed, double* observation) = 0;
  // `action` is already checked to be < spec().actions.size().
  virtual StepResult step(uint32_t action, double* observation) = 0;
  virtual std::vector<Experience> seed_experiences() { return {}; }
  // Real time (offer them and set spec().has_realtime together).
  virtual void realtime_start() { throw Unsupported("this environment has no real-time mode"); }
  virtual void realtime_submit(uint32_t) { throw Unsupported("this environment has no real-time mode"); }
  virtual bool realtime_wait(uint64_t /*timeout_ns*/, uint64_t& /*tick*/, double* /*observation*/,
                             StepResult& /*result*/, uint32_t& /*applied_action*/) {
    throw Unsupported("this environment has no real-time mode");
  }
  virtual void realtime_stop() {}
};

class Learner {
 public:
  virtual ~Learner() = default;
  virtual std::unique_ptr<Learner> clone() const = 0;
  // inputs: row-major count x num_inputs.
  virtual void update(const double* inputs, const double* outputs, uint32_t count) = 0;
  // Distribution over the output; empty when there is no prediction yet.
  virtual void predict(const double* input, std::vector<tx_outcome>& out) const = 0;
  // One draw; the default draws from predict(). Override for speed.
  virtual bool sample(const double* input, Rng& rng, double& out) const {
    thread_local std::vector<tx_outcome> dist;
    predict(input, dist);
    if (dist.empty()) return false;
    double u = rng.uniform(), acc = 0;
    for (const auto& o : dist) {
      acc += o.probability;
      if (u < acc) {
        out = o.value;
        return true;
      }
    }
    out = dist.back().value;
    return true;
  }
  virtual uint32_t num_members() const { return 1; }
  virtual void predict_member(uint32_t member, const double* input,
                              std::vector<tx_outcome>& out) const {
    if (member != 0) throw InvalidArgument("member index out of range");
    predict(input, out);
  }
};

class Model {
 public:
  virtual ~Model() = default;
  virtual std::unique_ptr<Model> clone() const = 0;
  virtual void update(const std::vector<Experience>& experiences) = 0;
  // False when the model cannot predict (s, h, a) yet.
  virtual bool sample(const double* state, const uint32_t* history, uint32_t history_length,
                      uint32_t action, Rng& rng, double* next_state, double& reward,
                      bool& terminal) const = 0;
  virtual ModelStats stats(const double* /*state*/, const uint32_t* /*history*/,
                           uint32_t /*history_length*/, uint32_t /*action*/) const {
    return {};
  }
  // Optional exact distribution: append (num_features + 3) doubles per
  // outcome (probability, reward, terminal, s'...) to `out`. Return false
  // when unsupported.
  virtual bool distribution(const double* /*state*/, const uint32_t* /*history*/,
                            uint32_t /*history_length*/, uint32_t /*action*/,
                            std::vector<double>& /*out*/) const {
    return false;
  }
};

struct Budget {
  uint64_t max_rollouts = 0;  // 0 = unlimited
  uint64_t deadline_ns = 0;   // 0 = none (on Host::now_ns)
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::unique_ptr<Planner> clone() const = 0;
  // May be called from several threads at once. Returns the work done.
  virtual uint64_t plan(const ModelRef& model, const ExplorerRef& explorer, const double* state,
                        const uint32_t* history, uint32_t history_length, const Budget& budget,
                        Rng& rng) = 0;
  virtual void action_values(const double* state, const uint32_t* history,
                             uint32_t history_length, double* values) const = 0;
  virtual void model_changed() {}
};

class Explorer {
 public:
  virtual ~Explorer() = default;
  virtual std::unique_ptr<Explorer> clone() const = 0;
  virtual uint32_t choose(const double* state, const double* values, uint32_t num_actions,
                          Rng& rng) const = 0;
  virtual bool has_planning_bonus() const { return false; }
  virtual double planning_bonus(const ModelStats& /*stats*/) const { return 0.0; }
  virtual void episode_end(double /*episode_return*/) {}
};

// Ties broken uniformly at random, as the book's argmax everywhere requires.
inline uint32_t argmax_random_tie(const double* values, uint32_t n, Rng& rng) {
  uint32_t best = 0, ties = 0;
  for (uint32_t a = 0; a < n; ++a) {
    if (a == 0 || values[a] > values[best]) {
      best = a;
      ties = 1;
    } else if (values[a] == values[best]) {
      ++ties;
      if (rng.index(ties) == 0) best = a;
    }
  }
  return best;
}

// ------------------------------------------------------------- adapters --
namespace detail {

template <class T>
const std::vector<ParamDef>& schema_of() {
  static const std::vector<ParamDef> schema = T::info().params;
  return schema;
}

template <class T>
const std::string& name_of() {
  static const std::string name = T::info().name;
  return name;
}

struct EnvHolder {
  std::unique_ptr<Env> impl;
  EnvSpecMirror spec;
  std::vector<Experience> seeds;
  std::vector<tx_experience> seeds_c;
};

inline void write_step(tx_step_result* r, const StepResult& s) {
  if (!r) return;
  if (TX_HAS_FIELD(r, tx_step_result, reward)) r->reward = s.reward;
  if (TX_HAS_FIELD(r, tx_step_result, terminated)) r->terminated = s.terminated;
  if (TX_HAS_FIELD(r, tx_step_result, truncated)) r->truncated = s.truncated;
}

inline void check_action(uint32_t action, uint32_t n, const std::string& who) {
  if (action >= n)
    throw InvalidArgument("action " + std::to_string(action) + " is out of range: '" + who +
                          "' has " + std::to_string(n) + " actions (0.." +
                          std::to_string(n ? n - 1 : 0) + ")");
}

inline const tx_env_vtable* env_vtable() {
  static const tx_env_vtable vt = [] {
    tx_env_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = [](void* self) { delete static_cast<EnvHolder*>(self); };
    v.copy = [](const void* self, void** out, tx_error* err) {
      return guarded(err, [&] {
        const auto* h = static_cast<const EnvHolder*>(self);
        auto* c = new EnvHolder{h->impl->clone(), h->spec, {}, {}};
        *out = c;
      });
    };
    v.spec = [](const void* self) { return static_cast<const EnvHolder*>(self)->spec.c(); };
    v.reset = [](void* self, uint64_t seed, double* obs, tx_error* err) {
      return guarded(err, [&] { static_cast<EnvHolder*>(self)->impl->reset(seed, obs); });
    };
    v.step = [](void* self, uint32_t action, double* obs, tx_step_result* r, tx_error* err) {
      return guarded(err, [&] {
        auto* h = static_cast<EnvHolder*>(self);
        check_action(action, h->spec.spec().num_actions(), h->spec.spec().name);
        write_step(r, h->impl->step(action, obs));
      });
    };
    v.seed_experiences = [](void* self, const tx_experience** out, uint32_t* count,
                            uint32_t* stride, tx_error* err) {
      return guarded(err, [&] {
        auto* h = static_cast<EnvHolder*>(self);
        h->seeds = h->impl->seed_experiences();
        h->seeds_c = experiences_to_c(h->seeds);
        *out = h->seeds_c.data();
        *count = static_cast<uint32_t>(h->seeds_c.size());
        *stride = sizeof(tx_experience);
      });
    };
    v.realtime_start = [](void* self, tx_error* err) {
      return guarded(err, [&] { static_cast<EnvHolder*>(self)->impl->realtime_start(); });
    };
    v.realtime_submit = [](void* self, uint32_t action, tx_error* err) {
      return guarded(err, [&] {
        auto* h = static_cast<EnvHolder*>(self);
        check_action(action, h->spec.spec().num_actions(), h->spec.spec().name);
        h->impl->realtime_submit(action);
      });
    };
    v.realtime_wait = [](void* self, uint64_t timeout_ns, uint64_t* tick, double* obs,
                         tx_step_result* r, uint32_t* applied, uint8_t* ticked, tx_error* err) {
      return guarded(err, [&] {
        StepResult s;
        uint64_t t = *tick;
        uint32_t a = 0;
        const bool ok = static_cast<EnvHolder*>(self)->impl->realtime_wait(timeout_ns, t, obs, s, a);
        *ticked = ok ? 1 : 0;
        if (ok) {
          *tick = t;
          *applied = a;
          write_step(r, s);
        }
      });
    };
    v.realtime_stop = [](void* self) { static_cast<EnvHolder*>(self)->impl->realtime_stop(); };
    return v;
  }();
  return &vt;
}

struct LearnerHolder {
  std::unique_ptr<Learner> impl;
};

inline tx_status write_outcomes(const std::vector<tx_outcome>& d, tx_outcome* out, uint32_t cap,
                                uint32_t* count) {
  *count = static_cast<uint32_t>(d.size());
  if (d.size() > cap) return TX_ERR_BUFFER_TOO_SMALL;
  std::copy(d.begin(), d.end(), out);
  return TX_OK;
}

inline const tx_learner_vtable* learner_vtable() {
  static const tx_learner_vtable vt = [] {
    tx_learner_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = [](void* self) { delete static_cast<LearnerHolder*>(self); };
    v.copy = [](const void* self, void** out, tx_error* err) {
      return guarded(err, [&] {
        *out = new LearnerHolder{static_cast<const LearnerHolder*>(self)->impl->clone()};
      });
    };
    v.update = [](void* self, const double* in, const double* outs, uint32_t count, tx_error* err) {
      return guarded(err, [&] { static_cast<LearnerHolder*>(self)->impl->update(in, outs, count); });
    };
    v.predict = [](const void* self, const double* in, tx_outcome* out, uint32_t cap,
                   uint32_t* count, tx_error* err) {
      tx_status st = TX_OK;
      const tx_status g = guarded(err, [&] {
        thread_local std::vector<tx_outcome> d;
        d.clear();
        static_cast<const LearnerHolder*>(self)->impl->predict(in, d);
        st = write_outcomes(d, out, cap, count);
      });
      if (g == TX_OK && st != TX_OK) write_error(err, "outcome buffer too small");
      return g != TX_OK ? g : st;
    };
    v.sample = [](const void* self, const double* in, tx_rng* rng, double* out, uint8_t* ok,
                  tx_error* err) {
      return guarded(err, [&] {
        *ok = static_cast<const LearnerHolder*>(self)->impl->sample(in, Rng::from(rng), *out) ? 1 : 0;
      });
    };
    v.num_members = [](const void* self) {
      return static_cast<const LearnerHolder*>(self)->impl->num_members();
    };
    v.predict_member = [](const void* self, uint32_t member, const double* in, tx_outcome* out,
                          uint32_t cap, uint32_t* count, tx_error* err) {
      tx_status st = TX_OK;
      const tx_status g = guarded(err, [&] {
        thread_local std::vector<tx_outcome> d;
        d.clear();
        static_cast<const LearnerHolder*>(self)->impl->predict_member(member, in, d);
        st = write_outcomes(d, out, cap, count);
      });
      if (g == TX_OK && st != TX_OK) write_error(err, "outcome buffer too small");
      return g != TX_OK ? g : st;
    };
    return v;
  }();
  return &vt;
}

struct ModelHolder {
  std::unique_ptr<Model> impl;
  uint32_t num_features = 0, num_actions = 0, history_length = 0;
  std::string name;
};

inline void check_history(uint32_t given, uint32_t k) {
  if (given > k)
    throw InvalidArgument("history of " + std::to_string(given) +
                          " actions is longer than the model's k = " + std::to_string(k));
}

inline const tx_model_vtable* model_vtable() {
  static const tx_model_vtable vt = [] {
    tx_model_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = [](void* self) { delete static_cast<ModelHolder*>(self); };
    v.copy = [](const void* self, void** out, tx_error* err) {
      return guarded(err, [&] {
        const auto* h = static_cast<const ModelHolder*>(self);
        *out = new ModelHolder{h->impl->clone(), h->num_features, h->num_actions,
                               h->history_length, h->name};
      });
    };
    v.update = [](void* self, const tx_experience* exps, uint32_t count, uint32_t stride,
                  tx_error* err) {
      return guarded(err, [&] {
        auto* h = static_cast<ModelHolder*>(self);
        std::vector<Experience> v;
        v.reserve(count);
        for (uint32_t i = 0; i < count; ++i) {
          const tx_experience& e = *strided(exps, stride ? stride : sizeof(tx_experience), i);
          check_action(e.action, h->num_actions, h->name);
          v.push_back(experience_from_c(e, h->num_features));
        }
        h->impl->update(v);
      });
    };
    v.sample = [](const void* self, const double* s, const uint32_t* hist, uint32_t hl,
                  uint32_t a, tx_rng* rng, double* next, tx_model_sample* out, uint8_t* known,
                  tx_error* err) {
      return guarded(err, [&] {
        const auto* h = static_cast<const ModelHolder*>(self);
        check_action(a, h->num_actions, h->name);
        check_history(hl, h->history_length);
        double r = 0;
        bool term = false;
        const bool ok = h->impl->sample(s, hist, hl, a, Rng::from(rng), next, r, term);
        *known = ok ? 1 : 0;
        if (ok) {
          if (TX_HAS_FIELD(out, tx_model_sample, reward)) out->reward = r;
          if (TX_HAS_FIELD(out, tx_model_sample, terminal)) out->terminal = term;
        }
      });
    };
    v.stats = [](const void* self, const double* s, const uint32_t* hist, uint32_t hl, uint32_t a,
                 tx_model_stats* out, tx_error* err) {
      return guarded(err, [&] {
        const auto* h = static_cast<const ModelHolder*>(self);
        check_action(a, h->num_actions, h->name);
        check_history(hl, h->history_length);
        const ModelStats st = h->impl->stats(s, hist, hl, a);
        if (TX_HAS_FIELD(out, tx_model_stats, members)) out->members = st.members;
        if (TX_HAS_FIELD(out, tx_model_stats, variance)) out->variance = st.variance;
        if (TX_HAS_FIELD(out, tx_model_stats, disagreement)) out->disagreement = st.disagreement;
        if (TX_HAS_FIELD(out, tx_model_stats, novelty)) out->novelty = st.novelty;
        if (TX_HAS_FIELD(out, tx_model_stats, visits)) out->visits = st.visits;
      });
    };
    v.distribution = [](const void* self, const double* s, const uint32_t* hist, uint32_t hl,
                        uint32_t a, double* out, uint32_t cap, uint32_t* count, tx_error* err) {
      tx_status st = TX_OK;
      const tx_status g = guarded(err, [&] {
        const auto* h = static_cast<const ModelHolder*>(self);
        check_action(a, h->num_actions, h->name);
        check_history(hl, h->history_length);
        thread_local std::vector<double> d;
        d.clear();
        if (!h->impl->distribution(s, hist, hl, a, d)) {
          st = TX_ERR_UNSUPPORTED;
          return;
        }
        const uint32_t width = h->num_features + 3;
        *count = static_cast<uint32_t>(d.size() / width);
        if (*count > cap) {
          st = TX_ERR_BUFFER_TOO_SMALL;
          return;
        }
        std::copy(d.begin(), d.end(), out);
      });
      if (g == TX_OK && st == TX_ERR_UNSUPPORTED) write_error(err, "model offers no distribution");
      if (g == TX_OK && st == TX_ERR_BUFFER_TOO_SMALL) write_error(err, "outcome buffer too small");
      return g != TX_OK ? g : st;
    };
    return v;
  }();
  return &vt;
}

struct PlannerHolder {
  std::unique_ptr<Planner> impl;
  uint32_t num_actions = 0, history_length = 0;
  std::string name;
};

inline const tx_planner_vtable* planner_vtable() {
  static const tx_planner_vtable vt = [] {
    tx_planner_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = [](void* self) { delete static_cast<PlannerHolder*>(self); };
    v.copy = [](const void* self, void** out, tx_error* err) {
      return guarded(err, [&] {
        const auto* h = static_cast<const PlannerHolder*>(self);
        *out = new PlannerHolder{h->impl->clone(), h->num_actions, h->history_length, h->name};
      });
    };
    v.plan = [](void* self, const tx_object* model, const tx_object* explorer, const double* s,
                const uint32_t* hist, uint32_t hl, const tx_plan_budget* budget, tx_rng* rng,
                uint64_t* rollouts, tx_error* err) {
      return guarded(err, [&] {
        auto* h = static_cast<PlannerHolder*>(self);
        if (!model) throw InvalidArgument("plan: no model given");
        check_history(hl, h->history_length);
        Budget b;
        if (budget && TX_HAS_FIELD(budget, tx_plan_budget, max_rollouts)) b.max_rollouts = budget->max_rollouts;
        if (budget && TX_HAS_FIELD(budget, tx_plan_budget, deadline_ns)) b.deadline_ns = budget->deadline_ns;
        if (b.max_rollouts == 0 && b.deadline_ns == 0)
          throw InvalidArgument("plan: budget has neither max_rollouts nor deadline_ns");
        const uint64_t n = h->impl->plan(ModelRef(model), ExplorerRef(explorer), s, hist, hl, b,
                                         Rng::from(rng));
        if (rollouts) *rollouts = n;
      });
    };
    v.action_values = [](const void* self, const double* s, const uint32_t* hist, uint32_t hl,
                         double* values, tx_error* err) {
      return guarded(err, [&] {
        const auto* h = static_cast<const PlannerHolder*>(self);
        check_history(hl, h->history_length);
        h->impl->action_values(s, hist, hl, values);
      });
    };
    v.model_changed = [](void* self) { static_cast<PlannerHolder*>(self)->impl->model_changed(); };
    return v;
  }();
  return &vt;
}

struct ExplorerHolder {
  std::unique_ptr<Explorer> impl;
};

inline const tx_explorer_vtable* explorer_vtable() {
  static const tx_explorer_vtable vt = [] {
    tx_explorer_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = [](void* self) { delete static_cast<ExplorerHolder*>(self); };
    v.copy = [](const void* self, void** out, tx_error* err) {
      return guarded(err, [&] {
        *out = new ExplorerHolder{static_cast<const ExplorerHolder*>(self)->impl->clone()};
      });
    };
    v.choose = [](const void* self, const double* s, const double* values, uint32_t n,
                  tx_rng* rng, uint32_t* action, tx_error* err) {
      return guarded(err, [&] {
        *action = static_cast<const ExplorerHolder*>(self)->impl->choose(s, values, n, Rng::from(rng));
      });
    };
    v.planning_bonus = [](const void* self, const tx_model_stats* st, double* bonus,
                          tx_error* err) {
      const auto* h = static_cast<const ExplorerHolder*>(self);
      if (!h->impl->has_planning_bonus()) {
        write_error(err, "explorer adds no planning bonus");
        return TX_ERR_UNSUPPORTED;
      }
      return guarded(err, [&] {
        ModelStats s;
        s.members = st->members;
        s.variance = st->variance;
        s.disagreement = st->disagreement;
        s.novelty = st->novelty;
        s.visits = st->visits;
        *bonus = h->impl->planning_bonus(s);
      });
    };
    v.episode_end = [](void* self, double ret) {
      try {
        static_cast<ExplorerHolder*>(self)->impl->episode_end(ret);
      } catch (...) {
      }
    };
    return v;
  }();
  return &vt;
}

template <class T>
constexpr tx_kind kind_of() {
  if constexpr (std::is_base_of_v<Env, T>) return TX_KIND_ENV;
  else if constexpr (std::is_base_of_v<Learner, T>) return TX_KIND_LEARNER;
  else if constexpr (std::is_base_of_v<Model, T>) return TX_KIND_MODEL;
  else if constexpr (std::is_base_of_v<Planner, T>) return TX_KIND_PLANNER;
  else {
    static_assert(std::is_base_of_v<Explorer, T>,
                  "a plugin class derives from tx::Env, Learner, Model, Planner or Explorer");
    return TX_KIND_EXPLORER;
  }
}

template <class T>
tx_status create(const tx_create_args* args, void** out, tx_error* err) {
  return guarded(err, [&] {
    if (!args || !args->host) throw InvalidArgument("create: no arguments or host");
    if (!TX_HAS_FIELD(args, tx_create_args, num_overrides))
      throw Error(TX_ERR_ABI, "create: tx_create_args from an older host is too small");
    const auto& schema = schema_of<T>();
    validate_params(args->host->params, args->params, schema, name_of<T>());
    Context ctx(args, &schema);
    auto impl = std::make_unique<T>(ctx);
    constexpr tx_kind kind = kind_of<T>();
    if constexpr (kind == TX_KIND_ENV) {
      auto* h = new EnvHolder{};
      h->spec.assign(impl->spec());
      h->impl = std::move(impl);
      *out = h;
    } else if constexpr (kind == TX_KIND_LEARNER) {
      *out = new LearnerHolder{std::move(impl)};
    } else if constexpr (kind == TX_KIND_MODEL) {
      const EnvSpec& e = ctx.env();
      *out = new ModelHolder{std::move(impl), e.num_features(), e.num_actions(),
                             ctx.history_length(), name_of<T>()};
    } else if constexpr (kind == TX_KIND_PLANNER) {
      *out = new PlannerHolder{std::move(impl), ctx.env().num_actions(), ctx.history_length(),
                               name_of<T>()};
    } else {
      *out = new ExplorerHolder{std::move(impl)};
    }
  });
}

template <class T>
const void* vtable_of() {
  constexpr tx_kind kind = kind_of<T>();
  if constexpr (kind == TX_KIND_ENV) return env_vtable();
  else if constexpr (kind == TX_KIND_LEARNER) return learner_vtable();
  else if constexpr (kind == TX_KIND_MODEL) return model_vtable();
  else if constexpr (kind == TX_KIND_PLANNER) return planner_vtable();
  else return explorer_vtable();
}

// Owns the descriptor and everything it points into.
class LibraryStore {
 public:
  struct Entry {
    Info info;
    std::vector<tx_param_spec> params;
    tx_kind kind;
    const void* vtable;
    tx_status (*create)(const tx_create_args*, void**, tx_error*);
  };
  LibraryStore(const char* name, std::vector<Entry> entries)
      : name_(name), entries_(std::move(entries)) {
    for (auto& e : entries_) {
      for (const auto& p : e.info.params) {
        tx_param_spec c{};
        c.struct_size = sizeof(c);
        c.name = p.name.c_str();
        c.type = p.type;
        c.default_value = p.required ? nullptr : p.default_value.c_str();
        c.description = p.description.c_str();
        c.has_min = p.has_min;
        c.has_max = p.has_max;
        c.min = p.min;
        c.max = p.max;
        c.choices = p.choices.empty() ? nullptr : p.choices.c_str();
        e.params.push_back(c);
      }
      tx_factory f{};
      f.struct_size = sizeof(f);
      f.kind = e.kind;
      f.name = e.info.name.c_str();
      f.version = e.info.version.c_str();
      f.description = e.info.description.c_str();
      f.num_params = static_cast<uint32_t>(e.params.size());
      f.params = e.params.data();
      f.param_stride = sizeof(tx_param_spec);
      f.vtable = e.vtable;
      f.create = e.create;
      factories_.push_back(f);
    }
    lib_.struct_size = sizeof(lib_);
    lib_.abi_major = TX_ABI_MAJOR;
    lib_.abi_minor = TX_ABI_MINOR;
    lib_.library_name = name_.c_str();
    lib_.num_factories = static_cast<uint32_t>(factories_.size());
    lib_.factories = factories_.data();
    lib_.factory_stride = sizeof(tx_factory);
  }
  const tx_library* c() const { return &lib_; }

 private:
  std::string name_;
  std::vector<Entry> entries_;
  std::vector<tx_factory> factories_;
  tx_library lib_{};
};

template <class T>
LibraryStore::Entry entry_of() {
  return {T::info(), {}, kind_of<T>(), vtable_of<T>(), &create<T>};
}

template <class... Ts>
const tx_library* library_entry(const char* library_name, const tx_host* host,
                                tx_error* err) noexcept {
  if (!host || host->struct_size < offsetof(tx_host, abi_minor) + sizeof(uint16_t)) {
    write_error(err, "no host description given");
    return nullptr;
  }
  if (host->abi_major != TX_ABI_MAJOR) {
    char msg[256];
    std::snprintf(msg, sizeof(msg), "plugin library '%s' was built for texplore ABI %d.%d, host has %d.%d",
                  library_name, TX_ABI_MAJOR, TX_ABI_MINOR, host->abi_major, host->abi_minor);
    write_error(err, msg);
    return nullptr;
  }
  try {
    static const LibraryStore store(library_name, {entry_of<Ts>()...});
    return store.c();
  } catch (const std::exception& e) {
    write_error(err, e.what());
    return nullptr;
  }
}

}  // namespace detail
}  // namespace tx

// Exports a plugin library with the given classes, e.g.
//   TEXPLORE_PLUGIN("two_rooms", TwoRooms)
// Each class derives from one of tx::Env, Learner, Model, Planner, Explorer,
// has a constructor taking `const tx::Context&`, and a `static tx::Info info()`.
#define TEXPLORE_PLUGIN(LIBRARY_NAME, ...)                                            \
  extern "C" TX_EXPORT const tx_library* texplore_plugin_entry(const tx_host* host,   \
                                                               tx_error* err) {       \
    return ::tx::detail::library_entry<__VA_ARGS__>(LIBRARY_NAME, host, err);         \
  }
