// C++ views over objects that live on the other side of the ABI: the host's
// services, and the objects of other plugins (a forest's trees, the model a
// planner plans on, ...). The host uses the same views, so there is one way
// to call a vtable. Failed calls throw tx::Error with the callee's message.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "texplore/abi.h"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/rng.hpp"
#include "texplore/sdk/spec.hpp"

namespace tx {

// True when a (possibly older, smaller) vtable offers function `fn`.
#define TX_VT_HAS(vt, type, fn) (TX_HAS_FIELD(vt, type, fn) && (vt)->fn != nullptr)

class Object;

// The get_extension member of a vtable of `kind` (NULL when the vtable is a
// 1.0 one or offers none): its offset differs per kind (abi.h).
inline tx_get_extension_fn vtable_get_extension(uint32_t kind, const void* vtable) {
  if (!vtable) return nullptr;
  switch (kind) {
    case TX_KIND_ENV: {
      auto* v = static_cast<const tx_env_vtable*>(vtable);
      return TX_VT_HAS(v, tx_env_vtable, get_extension) ? v->get_extension : nullptr;
    }
    case TX_KIND_LEARNER: {
      auto* v = static_cast<const tx_learner_vtable*>(vtable);
      return TX_VT_HAS(v, tx_learner_vtable, get_extension) ? v->get_extension : nullptr;
    }
    case TX_KIND_MODEL: {
      auto* v = static_cast<const tx_model_vtable*>(vtable);
      return TX_VT_HAS(v, tx_model_vtable, get_extension) ? v->get_extension : nullptr;
    }
    case TX_KIND_PLANNER: {
      auto* v = static_cast<const tx_planner_vtable*>(vtable);
      return TX_VT_HAS(v, tx_planner_vtable, get_extension) ? v->get_extension : nullptr;
    }
    case TX_KIND_EXPLORER: {
      auto* v = static_cast<const tx_explorer_vtable*>(vtable);
      return TX_VT_HAS(v, tx_explorer_vtable, get_extension) ? v->get_extension : nullptr;
    }
  }
  return nullptr;
}

// Extension `id` of an object of any kind, NULL when it offers none.
inline const void* object_extension(const tx_object* o, const char* id) {
  if (!o || !o->instance || !id) return nullptr;
  const tx_get_extension_fn fn = vtable_get_extension(o->kind, o->vtable);
  return fn ? fn(o->instance, id) : nullptr;
}

// The factory fields a reader may rely on, read with the size rules.
struct FactoryView {
  std::string name, id, version;
  uint32_t kind = 0;
  std::vector<std::string> features;
  bool declares_features = false;  // a 1.1 factory: `features` is its complete list
  bool has(const std::string& feature) const {
    for (const auto& f : features)
      if (f == feature) return true;
    return false;
  }
};

inline FactoryView view_factory(const tx_factory* f) {
  FactoryView v;
  if (!f) return v;
  v.kind = f->kind;
  v.name = f->name ? f->name : "";
  v.version = f->version ? f->version : "";
  if (TX_HAS_FIELD(f, tx_factory, id) && f->id) v.id = f->id;
  v.declares_features = TX_HAS_FIELD(f, tx_factory, features);
  if (v.declares_features && f->features)
    for (uint32_t i = 0; i < f->num_features; ++i)
      if (f->features[i]) v.features.emplace_back(f->features[i]);
  return v;
}

// The host's services, as seen by a plugin.
class Host {
 public:
  Host() = default;
  explicit Host(const tx_host* h) : h_(h) {}
  const tx_host* c() const { return h_; }
  bool valid() const { return h_ != nullptr; }

  void log(tx_log_level level, const std::string& source, const std::string& message) const {
    if (h_ && h_->log) h_->log(h_->host_data, level, source.c_str(), message.c_str());
  }
  uint64_t now_ns() const { return h_ && h_->now_ns ? h_->now_ns(h_->host_data) : 0; }
  Rng rng(uint64_t seed, uint64_t stream) const {
    tx_rng r{};
    if (h_ && h_->rng_init) h_->rng_init(h_->host_data, seed, stream, &r);
    else rng_init(seed, stream, &r);
    return Rng(r);
  }
  const tx_params_api* params_api() const { return h_ ? h_->params : nullptr; }

  // A host extension (TX_HOST_EXT_*), NULL when this host (e.g. a 1.0 one)
  // does not offer it.
  const void* extension(const char* id) const {
    if (!h_ || !TX_VT_HAS(h_, tx_host, get_extension)) return nullptr;
    return h_->get_extension(h_->host_data, id);
  }
  // The loaded plugin `name`'s factory, read with the size rules; false when
  // no such plugin is loaded or the host cannot tell.
  bool find_plugin(const std::string& name, FactoryView& out) const {
    const auto* ext = static_cast<const tx_host_plugins_ext*>(extension(TX_HOST_EXT_PLUGINS));
    if (!ext || !TX_VT_HAS(ext, tx_host_plugins_ext, find)) return false;
    const tx_factory* f = ext->find(h_->host_data, name.c_str());
    if (!f) return false;
    out = view_factory(f);
    return true;
  }
  // Loads a plugin library by path (a nested choice's `file:`).
  void load_plugin_file(const std::string& path) const {
    const auto* ext = static_cast<const tx_host_loader_ext*>(extension(TX_HOST_EXT_LOADER));
    if (!ext || !TX_VT_HAS(ext, tx_host_loader_ext, load_file))
      throw Unsupported("this host cannot load a plugin file named in a nested choice (" + path +
                        "); list it under plugins.files");
    tx_error err{};
    check(ext->load_file(h_->host_data, path.c_str(), &err), err, "");
  }

  // Creates another plugin's object (e.g. a learner named in YAML).
  inline Object create(tx_kind kind, const std::string& name, const tx_create_args& args) const;

 private:
  const tx_host* h_ = nullptr;
};

// Owning handle to another plugin's object; destroyed through the host so the
// library stays loaded as long as the object lives. Copy = deep copy.
class Object {
 public:
  Object() = default;
  Object(const tx_host* host, const tx_object& obj) : host_(host), obj_(obj) {}
  Object(const Object& o) : host_(o.host_) {
    if (o.valid()) {
      tx_error err{};
      tx_object copy{};
      copy.struct_size = sizeof(copy);
      check(host_->copy_object(host_->host_data, &o.obj_, &copy, &err), err, "copy");
      obj_ = copy;
    }
  }
  Object(Object&& o) noexcept : host_(o.host_), obj_(o.obj_) { o.obj_ = tx_object{}; }
  Object& operator=(Object o) noexcept {
    swap(o);
    return *this;
  }
  ~Object() { reset(); }
  void swap(Object& o) noexcept {
    std::swap(host_, o.host_);
    std::swap(obj_, o.obj_);
  }
  void reset() noexcept {
    if (valid()) host_->destroy_object(host_->host_data, &obj_);
    obj_ = tx_object{};
  }
  bool valid() const { return obj_.instance != nullptr && host_ != nullptr; }
  const tx_object* c() const { return &obj_; }
  tx_kind kind() const { return static_cast<tx_kind>(obj_.kind); }
  // Extension `id` of the object, NULL when it offers none.
  const void* extension(const char* id) const { return object_extension(&obj_, id); }

 private:
  const tx_host* host_ = nullptr;
  tx_object obj_{};
};

inline Object Host::create(tx_kind kind, const std::string& name, const tx_create_args& args) const {
  if (!h_ || !h_->create_object) throw StateError("host offers no create_object");
  tx_error err{};
  tx_object out{};
  out.struct_size = sizeof(out);
  check(h_->create_object(h_->host_data, kind, name.c_str(), &args, &out, &err), err, "");
  return Object(h_, out);
}

// Non-owning typed views. Construct from a tx_object (or an Object).
//
// A learner's prediction is checked where it enters: finite values and
// probabilities in [0, 1] that sum to 1 (within 1e-6), else predict() throws
// tx::Error naming the learner (`name`, e.g. its YAML path; "learner" when
// none is given) and the outcome at fault. A NaN probability would otherwise
// pass every comparison a model or planner makes and spread silently.
class LearnerRef {
 public:
  static constexpr double kProbabilitySumTolerance = 1e-6;

  LearnerRef() = default;
  explicit LearnerRef(const tx_object* o, const char* name = nullptr)
      : vt_(static_cast<const tx_learner_vtable*>(o->vtable)), self_(o->instance), name_(name) {}
  explicit LearnerRef(const Object& o, const char* name = nullptr) : LearnerRef(o.c(), name) {}

  void update(const double* inputs, const double* outputs, uint32_t count) const {
    tx_error err;
    check(vt_->update(self_, inputs, outputs, count, &err), err, "learner update");
  }
  // Fills `out` with the predicted distribution (empty when untrained).
  void predict(const double* input, std::vector<tx_outcome>& out) const {
    predict_impl(nullptr, input, out);
  }
  void predict_member(uint32_t member, const double* input, std::vector<tx_outcome>& out) const {
    predict_impl(&member, input, out);
  }
  bool sample(const double* input, Rng& rng, double& out) const {
    tx_error err;
    uint8_t ok = 0;
    check(vt_->sample(self_, input, rng.c(), &out, &ok, &err), err, "learner sample");
    if (ok && !std::isfinite(out))
      throw Error(TX_ERR_INTERNAL, who(nullptr) + " sampled a non-finite value (" + std::to_string(out) + ")");
    return ok != 0;
  }
  uint32_t members() const {
    return TX_VT_HAS(vt_, tx_learner_vtable, num_members) ? vt_->num_members(self_) : 1;
  }
  bool is_ensemble() const { return TX_VT_HAS(vt_, tx_learner_vtable, predict_member); }

 private:
  void predict_impl(const uint32_t* member, const double* input, std::vector<tx_outcome>& out) const {
    if (out.capacity() < 8) out.reserve(8);
    out.resize(out.capacity());
    for (;;) {
      tx_error err;
      uint32_t count = 0;
      const uint32_t cap = static_cast<uint32_t>(out.size());
      tx_status s;
      if (member && TX_VT_HAS(vt_, tx_learner_vtable, predict_member)) {
        s = vt_->predict_member(self_, *member, input, out.data(), cap, &count, &err);
      } else if (member && *member != 0) {
        // A single learner is its own member 0 (abi.h).
        throw InvalidArgument("member index " + std::to_string(*member) +
                              " is out of range: the learner is not an ensemble (1 member)");
      } else {
        s = vt_->predict(self_, input, out.data(), cap, &count, &err);
      }
      if (s == TX_ERR_BUFFER_TOO_SMALL && count > cap) {
        out.resize(count);
        continue;
      }
      check(s, err, "learner predict");
      out.resize(count);
      check_distribution(member, out);
      return;
    }
  }
  void check_distribution(const uint32_t* member, const std::vector<tx_outcome>& d) const {
    auto num = [](double v) {
      char buf[40];
      std::snprintf(buf, sizeof(buf), "%.9g", v);
      return std::string(buf);
    };
    double sum = 0;
    for (size_t i = 0; i < d.size(); ++i) {
      if (!std::isfinite(d[i].value))
        malformed(member, "outcome " + std::to_string(i) + " has the value " + num(d[i].value));
      if (!(d[i].probability >= 0 && d[i].probability <= 1))
        malformed(member, "outcome " + std::to_string(i) + " has the probability " + num(d[i].probability) +
                              ", outside [0, 1]");
      sum += d[i].probability;
    }
    if (!d.empty() && std::fabs(sum - 1.0) > kProbabilitySumTolerance)
      malformed(member, "its probabilities sum to " + num(sum) + ", not 1");
  }
  std::string who(const uint32_t* member) const {
    std::string w = name_ && *name_ ? std::string("learner '") + name_ + "'" : std::string("learner");
    if (member) w += " (member " + std::to_string(*member) + ")";
    return w;
  }
  [[noreturn]] void malformed(const uint32_t* member, const std::string& what) const {
    throw Error(TX_ERR_INTERNAL, who(member) + " predicted a malformed distribution: " + what);
  }
  const tx_learner_vtable* vt_ = nullptr;
  void* self_ = nullptr;
  const char* name_ = nullptr;  // for messages; outlives the view
};

class ModelRef {
 public:
  ModelRef() = default;
  explicit ModelRef(const tx_object* o)
      : vt_(static_cast<const tx_model_vtable*>(o->vtable)), self_(o->instance), obj_(o) {}
  explicit ModelRef(const Object& o) : ModelRef(o.c()) {}
  const tx_object* object() const { return obj_; }

  void update(const std::vector<Experience>& exps) const {
    const auto c = experiences_to_c(exps);
    tx_error err;
    check(vt_->update(self_, c.data(), static_cast<uint32_t>(c.size()), sizeof(tx_experience), &err),
          err, "model update");
  }
  // False when the model has no prediction for (s, h, a).
  bool sample(const double* state, const uint32_t* history, uint32_t history_length,
              uint32_t action, Rng& rng, double* next_state, double& reward,
              bool& terminal) const {
    tx_error err;
    tx_model_sample out;
    out.struct_size = sizeof(out);
    uint8_t known = 0;
    check(vt_->sample(self_, state, history, history_length, action, rng.c(), next_state, &out,
                      &known, &err),
          err, "model sample");
    if (!known) return false;
    reward = out.reward;
    terminal = out.terminal != 0;
    return true;
  }
  ModelStats stats(const double* state, const uint32_t* history, uint32_t history_length,
                   uint32_t action) const {
    tx_error err;
    tx_model_stats out{};
    out.struct_size = sizeof(out);
    check(vt_->stats(self_, state, history, history_length, action, &out, &err), err,
          "model stats");
    return {out.members, out.variance, out.disagreement, out.novelty, out.visits};
  }
  // The TX_STATS_* bits the model states it fills (TX_MODEL_EXT_STATS);
  // false when it states nothing.
  bool stats_provided(uint32_t& bits) const {
    const auto* ext = static_cast<const tx_model_stats_ext*>(object_extension(obj_, TX_MODEL_EXT_STATS));
    if (!ext || !TX_VT_HAS(ext, tx_model_stats_ext, provided)) return false;
    bits = ext->provided(self_);
    return true;
  }
  // The model's members (TX_MODEL_EXT_MEMBERS), NULL when it offers none.
  const tx_model_members_ext* members() const {
    const auto* ext = static_cast<const tx_model_members_ext*>(object_extension(obj_, TX_MODEL_EXT_MEMBERS));
    if (!ext || !TX_VT_HAS(ext, tx_model_members_ext, num_members) ||
        !TX_VT_HAS(ext, tx_model_members_ext, sample_member))
      return nullptr;
    return ext;
  }
  uint32_t num_members() const {
    const tx_model_members_ext* ext = members();
    return ext ? ext->num_members(self_) : 1;
  }
  // As sample(), from member `member` alone; the model must offer members.
  bool sample_member(uint32_t member, const double* state, const uint32_t* history, uint32_t history_length,
                     uint32_t action, Rng& rng, double* next_state, double& reward, bool& terminal) const {
    const tx_model_members_ext* ext = members();
    if (!ext) throw Unsupported("model sample_member: the model offers no members (" TX_MODEL_EXT_MEMBERS ")");
    tx_error err;
    tx_model_sample out;
    out.struct_size = sizeof(out);
    uint8_t known = 0;
    check(ext->sample_member(self_, member, state, history, history_length, action, rng.c(), next_state, &out,
                             &known, &err),
          err, "model sample_member");
    if (!known) return false;
    reward = out.reward;
    terminal = out.terminal != 0;
    return true;
  }
  // The probability of one next state (TX_MODEL_EXT_PROBABILITY), NULL
  // when the model does not offer it.
  const tx_model_probability_ext* probability() const {
    const auto* ext =
        static_cast<const tx_model_probability_ext*>(object_extension(obj_, TX_MODEL_EXT_PROBABILITY));
    if (!ext || !TX_VT_HAS(ext, tx_model_probability_ext, next_state_probability)) return nullptr;
    return ext;
  }
  // The probability that (s, h, a) leads to `next_state`; false when the
  // model cannot predict (s, h, a). The model must offer it.
  bool next_state_probability(const double* state, const uint32_t* history, uint32_t history_length,
                              uint32_t action, const double* next_state, double& p) const {
    const tx_model_probability_ext* ext = probability();
    if (!ext)
      throw Unsupported("model next_state_probability: the model offers none (" TX_MODEL_EXT_PROBABILITY ")");
    tx_error err;
    uint8_t known = 0;
    check(ext->next_state_probability(self_, state, history, history_length, action, next_state, &p, &known, &err),
          err, "model next_state_probability");
    return known != 0;
  }
  // Whether the model offers distribution() at all (a query may still be
  // refused, e.g. for too many outcomes).
  bool has_distribution() const { return TX_VT_HAS(vt_, tx_model_vtable, distribution); }
  // Full outcome distribution, (num_features + 3) doubles per outcome (see
  // abi.h). Returns false when the model does not offer it.
  bool distribution(const double* state, const uint32_t* history, uint32_t history_length,
                    uint32_t action, uint32_t num_features, std::vector<double>& buf,
                    uint32_t& count) const {
    if (!TX_VT_HAS(vt_, tx_model_vtable, distribution)) return false;
    const uint32_t width = num_features + 3;
    if (buf.size() < 16 * width) buf.resize(16 * width);
    for (;;) {
      tx_error err;
      const uint32_t cap = static_cast<uint32_t>(buf.size() / width);
      const tx_status s = vt_->distribution(self_, state, history, history_length, action,
                                            buf.data(), cap, &count, &err);
      if (s == TX_ERR_UNSUPPORTED) return false;
      if (s == TX_ERR_BUFFER_TOO_SMALL && count > cap) {
        buf.resize(static_cast<size_t>(count) * width);
        continue;
      }
      check(s, err, "model distribution");
      return true;
    }
  }

 private:
  const tx_model_vtable* vt_ = nullptr;
  void* self_ = nullptr;
  const tx_object* obj_ = nullptr;
};

class ExplorerRef {
 public:
  ExplorerRef() = default;
  explicit ExplorerRef(const tx_object* o)
      : vt_(o ? static_cast<const tx_explorer_vtable*>(o->vtable) : nullptr),
        self_(o ? o->instance : nullptr),
        obj_(o) {}
  explicit ExplorerRef(const Object& o) : ExplorerRef(o.c()) {}
  bool valid() const { return vt_ != nullptr; }
  const tx_object* object() const { return obj_; }

  // The targeted-exploration extensions (abi.h), NULL when not offered.
  const tx_explorer_planning_reward_ext* planning_reward_ext() const {
    const auto* e = static_cast<const tx_explorer_planning_reward_ext*>(ext(TX_EXPLORER_EXT_PLANNING_REWARD));
    return e && TX_VT_HAS(e, tx_explorer_planning_reward_ext, reward) &&
                   TX_VT_HAS(e, tx_explorer_planning_reward_ext, stats_needed)
               ? e
               : nullptr;
  }
  const tx_explorer_objectives_ext* objectives_ext() const {
    const auto* e = static_cast<const tx_explorer_objectives_ext*>(ext(TX_EXPLORER_EXT_OBJECTIVES));
    return e && TX_VT_HAS(e, tx_explorer_objectives_ext, act) ? e : nullptr;
  }
  const tx_explorer_observer_ext* observer_ext() const {
    const auto* e = static_cast<const tx_explorer_observer_ext*>(ext(TX_EXPLORER_EXT_OBSERVER));
    return e && TX_VT_HAS(e, tx_explorer_observer_ext, observe) ? e : nullptr;
  }
  const tx_explorer_prediction_error_ext* prediction_error_ext() const {
    const auto* e = static_cast<const tx_explorer_prediction_error_ext*>(ext(TX_EXPLORER_EXT_PREDICTION_ERROR));
    return e && TX_VT_HAS(e, tx_explorer_prediction_error_ext, observe_error) ? e : nullptr;
  }
  const tx_explorer_model_view_ext* model_view_ext() const {
    const auto* e = static_cast<const tx_explorer_model_view_ext*>(ext(TX_EXPLORER_EXT_MODEL_VIEW));
    return e && TX_VT_HAS(e, tx_explorer_model_view_ext, member) ? e : nullptr;
  }
  const tx_explorer_strategies_ext* strategies_ext() const {
    const auto* e = static_cast<const tx_explorer_strategies_ext*>(ext(TX_EXPLORER_EXT_STRATEGIES));
    return e && TX_VT_HAS(e, tx_explorer_strategies_ext, current) ? e : nullptr;
  }
  // The strategies' names (book Alg. 6.3's E); empty without the extension.
  std::vector<std::string> strategy_names() const {
    std::vector<std::string> names;
    if (const auto* e = strategies_ext()) {
      const uint32_t n = e->num_strategies(self_);
      for (uint32_t i = 0; i < n; ++i) {
        const char* name = e->strategy_name(self_, i);
        names.emplace_back(name ? name : "");
      }
    }
    return names;
  }
  // [act] Their weights now; empty without the extension.
  std::vector<double> strategy_weights() const {
    std::vector<double> w;
    if (const auto* e = strategies_ext()) {
      const uint32_t n = e->num_strategies(self_);
      for (uint32_t i = 0; i < n; ++i) w.push_back(e->weight(self_, i));
    }
    return w;
  }

  // The planning reward of a step (planning_reward_ext must be offered).
  PlanningReward planning_reward(const PlanningStep& step) const {
    const auto* e = planning_reward_ext();
    if (!e) throw Unsupported("explorer planning_reward: not offered (" TX_EXPLORER_EXT_PLANNING_REWARD ")");
    return call_reward(step, [&](const tx_planning_step* c, tx_planning_reward* out, tx_error* err) {
      return e->reward(self_, c, out, err);
    });
  }
  uint32_t num_objectives() const {
    const auto* e = objectives_ext();
    return e ? e->num_objectives(self_) : 1;
  }
  uint32_t objective_stats_needed(uint32_t objective) const {
    const auto* e = objectives_ext();
    if (!e) throw Unsupported("explorer objective_stats_needed: no objectives (" TX_EXPLORER_EXT_OBJECTIVES ")");
    return e->stats_needed(self_, objective);
  }
  PlanningReward objective_reward(uint32_t objective, const PlanningStep& step) const {
    const auto* e = objectives_ext();
    if (!e) throw Unsupported("explorer objective_reward: no objectives (" TX_EXPLORER_EXT_OBJECTIVES ")");
    return call_reward(step, [&](const tx_planning_step* c, tx_planning_reward* out, tx_error* err) {
      return e->reward(self_, objective, c, out, err);
    });
  }
  // [act] values: num_objectives x num_actions.
  uint32_t act(const double* state, const double* values, uint32_t num_objectives, uint32_t num_actions,
               Rng& rng) const {
    const auto* e = objectives_ext();
    if (!e) throw Unsupported("explorer act: no objectives (" TX_EXPLORER_EXT_OBJECTIVES ")");
    tx_error err;
    uint32_t a = 0;
    check(e->act(self_, state, values, num_objectives, num_actions, rng.c(), &a, &err), err, "explorer act");
    return a;
  }
  // [act] Does nothing for an explorer without the observer extension.
  void observe(const Experience& x) const {
    const auto* e = observer_ext();
    if (!e) return;
    const tx_experience c = experience_to_c(x);
    tx_error err;
    check(e->observe(self_, &c, &err), err, "explorer observe");
  }
  // Whether the explorer wants the model's prediction errors (the
  // extension offered and, when it says, wanted).
  bool wants_prediction_errors() const {
    const auto* e = prediction_error_ext();
    if (!e) return false;
    return !TX_VT_HAS(e, tx_explorer_prediction_error_ext, wanted) || e->wanted(self_) != 0;
  }
  // [act] Does nothing for an explorer without the prediction-error extension.
  void observe_prediction_error(const Experience& x, double error) const {
    const auto* e = prediction_error_ext();
    if (!e) return;
    const tx_experience c = experience_to_c(x);
    tx_error err;
    check(e->observe_error(self_, &c, error, &err), err, "explorer observe_error");
  }
  uint32_t view_kind() const {
    const auto* e = model_view_ext();
    return e && TX_VT_HAS(e, tx_explorer_model_view_ext, kind) ? e->kind(self_) : uint32_t{TX_MODEL_VIEW_AGGREGATE};
  }
  uint32_t view_member(uint32_t num_members) const {
    const auto* e = model_view_ext();
    if (!e) return 0;
    uint32_t m = 0;
    tx_error err;
    check(e->member(self_, num_members, &m, &err), err, "explorer view member");
    if (m >= num_members)
      throw Error(TX_ERR_INTERNAL, "explorer view member: " + std::to_string(m) + " of " + std::to_string(num_members));
    return m;
  }

  uint32_t choose(const double* state, const double* values, uint32_t num_actions, Rng& rng) const {
    tx_error err;
    uint32_t a = 0;
    check(vt_->choose(self_, state, values, num_actions, rng.c(), &a, &err), err,
          "explorer choose");
    return a;
  }
  // Whether the explorer offers a planning bonus. A 1.1 explorer leaves the
  // pointer NULL when it has none; a 1.0 one may still answer
  // TX_ERR_UNSUPPORTED, for which planning_bonus() gives 0.
  bool has_bonus() const { return vt_ && TX_VT_HAS(vt_, tx_explorer_vtable, planning_bonus); }
  bool has_episode_end() const { return vt_ && TX_VT_HAS(vt_, tx_explorer_vtable, episode_end); }
  // 0 when the explorer adds no planning bonus.
  double planning_bonus(const ModelStats& s) const {
    if (!has_bonus()) return 0.0;
    tx_model_stats c{};
    c.struct_size = sizeof(c);
    c.members = s.members;
    c.variance = s.variance;
    c.disagreement = s.disagreement;
    c.novelty = s.novelty;
    c.visits = s.visits;
    double bonus = 0;
    tx_error err;
    const tx_status st = vt_->planning_bonus(self_, &c, &bonus, &err);
    if (st == TX_ERR_UNSUPPORTED) return 0.0;
    check(st, err, "explorer planning_bonus");
    return bonus;
  }
  void episode_end(double episode_return) const {
    if (vt_ && TX_VT_HAS(vt_, tx_explorer_vtable, episode_end)) vt_->episode_end(self_, episode_return);
  }

 private:
  const void* ext(const char* id) const { return object_extension(obj_, id); }
  template <class Call>
  static PlanningReward call_reward(const PlanningStep& step, Call&& call) {
    tx_model_stats cs{};
    cs.struct_size = sizeof(cs);
    if (step.stats) {
      cs.members = step.stats->members;
      cs.variance = step.stats->variance;
      cs.disagreement = step.stats->disagreement;
      cs.novelty = step.stats->novelty;
      cs.visits = step.stats->visits;
    }
    tx_planning_step c{};
    c.struct_size = sizeof(c);
    c.state = step.state;
    c.history = step.history;
    c.history_length = step.history_length;
    c.action = step.action;
    c.next_state = step.next_state;
    c.reward = step.reward;
    c.terminal = step.terminal ? 1 : 0;
    c.stats = step.stats ? &cs : nullptr;
    tx_planning_reward out{};
    out.struct_size = sizeof(out);
    out.task_weight = 1;
    tx_error err;
    check(call(&c, &out, &err), err, "explorer planning reward");
    PlanningReward r{out.task_weight, out.intrinsic, out.ends != 0};
    if (!std::isfinite(r.task_weight) || !std::isfinite(r.intrinsic))
      throw Error(TX_ERR_INTERNAL, "explorer planning reward: not finite (task weight " + std::to_string(r.task_weight) +
                                       ", intrinsic " + std::to_string(r.intrinsic) + ")");
    return r;
  }
  const tx_explorer_vtable* vt_ = nullptr;
  void* self_ = nullptr;
  const tx_object* obj_ = nullptr;
};

// How a planner turns a simulated step's model reward into the reward it
// plans on, whatever the explorer offers: the planning reward extension
// when it has one, else the model reward plus the planning bonus, else the
// model reward. Probe once per plan() call; reward() is [const].
class RewardShaping {
 public:
  RewardShaping() = default;
  explicit RewardShaping(const ExplorerRef& explorer) : explorer_(explorer) {
    if (!explorer.valid()) return;
    if (const auto* e = explorer.planning_reward_ext()) {
      ext_ = true;
      stats_ = e->stats_needed(explorer.object()->instance) != 0;
    } else if (explorer.has_bonus()) {
      bonus_ = true;
      stats_ = true;
    }
  }
  // False: plan on the model's reward as it is (no statistics needed).
  bool active() const { return ext_ || bonus_; }
  // True when reward() reads the model's statistics of (s, h, a).
  bool needs_stats() const { return stats_; }
  // `stats` may be null unless needs_stats(). `ends` (may be null) is set
  // when the explorer ends the simulated trajectory after this step.
  double reward(const ModelStats* stats, const double* s, const uint32_t* h, uint32_t hl, uint32_t a,
                const double* next, double r, bool terminal, bool* ends = nullptr) const {
    if (ends) *ends = false;
    if (ext_) {
      PlanningStep step;
      step.state = s;
      step.history = h;
      step.history_length = hl;
      step.action = a;
      step.next_state = next;
      step.reward = r;
      step.terminal = terminal;
      step.stats = stats_ ? stats : nullptr;
      const PlanningReward pr = explorer_.planning_reward(step);
      if (ends) *ends = pr.ends;
      return pr.of(r);
    }
    if (bonus_) return r + explorer_.planning_bonus(stats ? *stats : ModelStats{});
    return r;
  }

 private:
  ExplorerRef explorer_;
  bool ext_ = false, bonus_ = false, stats_ = false;
};

class PlannerRef {
 public:
  PlannerRef() = default;
  explicit PlannerRef(const tx_object* o)
      : vt_(static_cast<const tx_planner_vtable*>(o->vtable)), self_(o->instance), obj_(o) {}
  explicit PlannerRef(const Object& o) : PlannerRef(o.c()) {}

  // TX_PLANNER_EXT_OBSERVER, NULL when not offered (a 1.2 planner, or one
  // that learns from the model alone).
  const tx_planner_observer_ext* observer_ext() const {
    const auto* e = static_cast<const tx_planner_observer_ext*>(object_extension(obj_, TX_PLANNER_EXT_OBSERVER));
    return e && TX_VT_HAS(e, tx_planner_observer_ext, observe) ? e : nullptr;
  }
  // [any] Does nothing for a planner without the observer extension.
  void observe(const Experience& x) const {
    const auto* e = observer_ext();
    if (!e) return;
    const tx_experience c = experience_to_c(x);
    tx_error err;
    check(e->observe(self_, &c, &err), err, "planner observe");
  }
  void episode_end() const {
    const auto* e = observer_ext();
    if (e && TX_VT_HAS(e, tx_planner_observer_ext, episode_end) && e->episode_end) e->episode_end(self_);
  }

  // `stop` (may be NULL) ends the call early once it reads true.
  uint64_t plan(const tx_object* model, const tx_object* explorer, const double* state,
                const uint32_t* history, uint32_t history_length, uint64_t max_rollouts,
                uint64_t deadline_ns, Rng& rng, const std::atomic<bool>* stop = nullptr) const {
    if (!stop) return plan(model, explorer, state, history, history_length, max_rollouts, deadline_ns, rng, nullptr,
                           nullptr);
    return plan(model, explorer, state, history, history_length, max_rollouts, deadline_ns, rng,
                [](void* data) -> uint8_t {
                  return static_cast<const std::atomic<bool>*>(data)->load(std::memory_order_relaxed) ? 1 : 0;
                },
                const_cast<std::atomic<bool>*>(stop));
  }
  // As above with the budget's stop condition itself ([any]: polled from
  // the planning thread).
  uint64_t plan(const tx_object* model, const tx_object* explorer, const double* state,
                const uint32_t* history, uint32_t history_length, uint64_t max_rollouts,
                uint64_t deadline_ns, Rng& rng, uint8_t (*should_stop)(void*), void* stop_data) const {
    tx_plan_budget budget{};
    budget.struct_size = sizeof(budget);
    budget.max_rollouts = max_rollouts;
    budget.deadline_ns = deadline_ns;
    budget.should_stop = should_stop;
    budget.stop_data = stop_data;
    uint64_t done = 0;
    tx_error err;
    check(vt_->plan(self_, model, explorer, state, history, history_length, &budget, rng.c(),
                    &done, &err),
          err, "planner plan");
    return done;
  }
  void action_values(const double* state, const uint32_t* history, uint32_t history_length,
                     double* values) const {
    tx_error err;
    check(vt_->action_values(self_, state, history, history_length, values, &err), err,
          "planner action_values");
  }
  void model_changed() const {
    if (TX_VT_HAS(vt_, tx_planner_vtable, model_changed)) vt_->model_changed(self_);
  }

 private:
  const tx_planner_vtable* vt_ = nullptr;
  void* self_ = nullptr;
  const tx_object* obj_ = nullptr;
};

class EnvRef {
 public:
  EnvRef() = default;
  explicit EnvRef(const tx_object* o)
      : obj_(o), vt_(static_cast<const tx_env_vtable*>(o->vtable)), self_(o->instance) {}
  explicit EnvRef(const Object& o) : EnvRef(o.c()) {}

  const tx_env_spec* spec_c() const { return vt_->spec(self_); }
  EnvSpec spec() const { return spec_from_c(spec_c()); }
  void reset(uint64_t seed, double* observation) const {
    tx_error err;
    check(vt_->reset(self_, seed, observation, &err), err, "env reset");
  }
  StepResult step(uint32_t action, double* observation) const {
    tx_error err;
    tx_step_result r{};
    r.struct_size = sizeof(r);
    check(vt_->step(self_, action, observation, &r, &err), err, "env step");
    return {r.reward, r.terminated != 0, r.truncated != 0};
  }
  std::vector<Experience> seed_experiences(uint32_t num_features) const {
    const tx_experience* arr = nullptr;
    uint32_t count = 0, stride = 0;
    tx_error err;
    check(vt_->seed_experiences(self_, &arr, &count, &stride, &err), err, "env seed_experiences");
    std::vector<Experience> out;
    for (uint32_t i = 0; i < count; ++i)
      out.push_back(experience_from_c(*strided(arr, stride ? stride : sizeof(tx_experience), i),
                                      num_features));
    return out;
  }
  bool has_realtime() const {
    const tx_env_spec* s = spec_c();
    return s && TX_HAS_FIELD(s, tx_env_spec, has_realtime) && s->has_realtime &&
           TX_VT_HAS(vt_, tx_env_vtable, realtime_start) && TX_VT_HAS(vt_, tx_env_vtable, realtime_submit) &&
           TX_VT_HAS(vt_, tx_env_vtable, realtime_wait) && TX_VT_HAS(vt_, tx_env_vtable, realtime_stop);
  }
  void realtime_start() const {
    require_realtime("realtime_start");
    tx_error err;
    check(vt_->realtime_start(self_, &err), err, "env realtime_start");
  }
  void realtime_submit(uint32_t action) const {
    require_realtime("realtime_submit");
    tx_error err;
    check(vt_->realtime_submit(self_, action, &err), err, "env realtime_submit");
  }
  // False on timeout.
  bool realtime_wait(uint64_t timeout_ns, uint64_t& tick, double* observation, StepResult& result,
                     uint32_t& applied_action) const {
    require_realtime("realtime_wait");
    tx_error err;
    tx_step_result r{};
    r.struct_size = sizeof(r);
    uint8_t ticked = 0;
    check(vt_->realtime_wait(self_, timeout_ns, &tick, observation, &r, &applied_action, &ticked,
                             &err),
          err, "env realtime_wait");
    if (!ticked) return false;
    result = {r.reward, r.terminated != 0, r.truncated != 0};
    return true;
  }
  void realtime_stop() const {
    if (TX_VT_HAS(vt_, tx_env_vtable, realtime_stop)) vt_->realtime_stop(self_);
  }
  // The domain's own dynamics (TX_ENV_EXT_TRUE_MODEL), NULL when the env
  // does not offer them.
  const tx_env_true_model_ext* true_model() const {
    const auto* ext = static_cast<const tx_env_true_model_ext*>(object_extension(obj_, TX_ENV_EXT_TRUE_MODEL));
    if (!ext || !TX_VT_HAS(ext, tx_env_true_model_ext, max_outcomes) ||
        !TX_VT_HAS(ext, tx_env_true_model_ext, sample_transitions))
      return nullptr;
    return ext;
  }
  // Draws a state of the domain into `state` and the true distribution of
  // the next observation after `action` from it into `outcomes`
  // ((num_features + 3) doubles per outcome, `count` of them).
  void sample_transitions(Rng& rng, uint32_t action, uint32_t num_features, double* state,
                          std::vector<double>& outcomes, uint32_t& count) const {
    const tx_env_true_model_ext* ext = true_model();
    if (!ext) throw Unsupported("env sample_transitions: the env offers no true model (" TX_ENV_EXT_TRUE_MODEL ")");
    outcomes.resize(static_cast<size_t>(ext->max_outcomes(self_)) * (num_features + 3));
    tx_error err;
    check(ext->sample_transitions(self_, rng.c(), action, state, outcomes.data(), &count, &err), err,
          "env sample_transitions");
    outcomes.resize(static_cast<size_t>(count) * (num_features + 3));
  }

 private:
  void require_realtime(const char* fn) const {
    const bool offered = TX_VT_HAS(vt_, tx_env_vtable, realtime_start) &&
                         TX_VT_HAS(vt_, tx_env_vtable, realtime_submit) &&
                         TX_VT_HAS(vt_, tx_env_vtable, realtime_wait);
    if (!offered) throw Unsupported(std::string(fn) + ": this environment has no real-time mode");
  }
  const tx_object* obj_ = nullptr;
  const tx_env_vtable* vt_ = nullptr;
  void* self_ = nullptr;
};

}  // namespace tx
