// C++ views over objects that live on the other side of the ABI: the host's
// services, and the objects of other plugins (a forest's trees, the model a
// planner plans on, ...). The host uses the same views, so there is one way
// to call a vtable. Failed calls throw tx::Error with the callee's message.
#pragma once

#include <cstdint>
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
  tx_kind kind() const { return obj_.kind; }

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
class LearnerRef {
 public:
  LearnerRef() = default;
  explicit LearnerRef(const tx_object* o)
      : vt_(static_cast<const tx_learner_vtable*>(o->vtable)), self_(o->instance) {}
  explicit LearnerRef(const Object& o) : LearnerRef(o.c()) {}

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
    return ok != 0;
  }
  uint32_t members() const {
    return TX_VT_HAS(vt_, tx_learner_vtable, num_members) ? vt_->num_members(self_) : 1;
  }

 private:
  void predict_impl(const uint32_t* member, const double* input, std::vector<tx_outcome>& out) const {
    if (out.capacity() < 8) out.reserve(8);
    out.resize(out.capacity());
    for (;;) {
      tx_error err;
      uint32_t count = 0;
      const uint32_t cap = static_cast<uint32_t>(out.size());
      tx_status s;
      if (member) {
        if (!TX_VT_HAS(vt_, tx_learner_vtable, predict_member))
          throw Unsupported("learner has no per-member predictions");
        s = vt_->predict_member(self_, *member, input, out.data(), cap, &count, &err);
      } else {
        s = vt_->predict(self_, input, out.data(), cap, &count, &err);
      }
      if (s == TX_ERR_BUFFER_TOO_SMALL && count > cap) {
        out.resize(count);
        continue;
      }
      check(s, err, "learner predict");
      out.resize(count);
      return;
    }
  }
  const tx_learner_vtable* vt_ = nullptr;
  void* self_ = nullptr;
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
        self_(o ? o->instance : nullptr) {}
  explicit ExplorerRef(const Object& o) : ExplorerRef(o.c()) {}
  bool valid() const { return vt_ != nullptr; }

  uint32_t choose(const double* state, const double* values, uint32_t num_actions, Rng& rng) const {
    tx_error err;
    uint32_t a = 0;
    check(vt_->choose(self_, state, values, num_actions, rng.c(), &a, &err), err,
          "explorer choose");
    return a;
  }
  bool has_bonus() const { return vt_ && TX_VT_HAS(vt_, tx_explorer_vtable, planning_bonus); }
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
  const tx_explorer_vtable* vt_ = nullptr;
  void* self_ = nullptr;
};

class PlannerRef {
 public:
  PlannerRef() = default;
  explicit PlannerRef(const tx_object* o)
      : vt_(static_cast<const tx_planner_vtable*>(o->vtable)), self_(o->instance) {}
  explicit PlannerRef(const Object& o) : PlannerRef(o.c()) {}

  uint64_t plan(const tx_object* model, const tx_object* explorer, const double* state,
                const uint32_t* history, uint32_t history_length, uint64_t max_rollouts,
                uint64_t deadline_ns, Rng& rng) const {
    tx_plan_budget budget{};
    budget.struct_size = sizeof(budget);
    budget.max_rollouts = max_rollouts;
    budget.deadline_ns = deadline_ns;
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
  void model_changed() const { vt_->model_changed(self_); }

 private:
  const tx_planner_vtable* vt_ = nullptr;
  void* self_ = nullptr;
};

class EnvRef {
 public:
  EnvRef() = default;
  explicit EnvRef(const tx_object* o)
      : vt_(static_cast<const tx_env_vtable*>(o->vtable)), self_(o->instance) {}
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
    return TX_HAS_FIELD(s, tx_env_spec, has_realtime) && s->has_realtime &&
           TX_VT_HAS(vt_, tx_env_vtable, realtime_stop);
  }
  void realtime_start() const {
    tx_error err;
    check(vt_->realtime_start(self_, &err), err, "env realtime_start");
  }
  void realtime_submit(uint32_t action) const {
    tx_error err;
    check(vt_->realtime_submit(self_, action, &err), err, "env realtime_submit");
  }
  // False on timeout.
  bool realtime_wait(uint64_t timeout_ns, uint64_t& tick, double* observation, StepResult& result,
                     uint32_t& applied_action) const {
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
  void realtime_stop() const { vt_->realtime_stop(self_); }

 private:
  const tx_env_vtable* vt_ = nullptr;
  void* self_ = nullptr;
};

}  // namespace tx
