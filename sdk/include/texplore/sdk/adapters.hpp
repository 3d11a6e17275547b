// The adapters that turn a plugin class into the C vtables of abi.h, one
// vtable per class. They enforce the contracts a class could otherwise break
// by accident: every exception is caught at the boundary (also in the void
// functions, where it is logged), action indices and history lengths are
// checked, an environment cannot be stepped before a reset or after its
// episode ended, and optional functions are present only when the class
// overrides them.
#pragma once

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "texplore/abi.h"
#include "texplore/sdk/bases.hpp"
#include "texplore/sdk/context.hpp"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/handles.hpp"
#include "texplore/sdk/spec.hpp"

// True when class T declares (overrides) member `fn` of base B itself or in
// a base between them: then &T::fn is not B's member pointer.
#define TX_OVERRIDES(T, B, fn) (!std::is_same_v<decltype(&T::fn), decltype(&B::fn)>)

namespace tx {
namespace detail {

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
const std::vector<ParamDef>& schema_of() {
  static const std::vector<ParamDef> schema = T::info().params;
  return schema;
}

template <class T>
const std::string& name_of() {
  static const std::string name = T::info().name;
  return name;
}

// What every holder keeps besides the plugin object: who it is (messages)
// and the host (logging failures of functions that cannot return one).
struct HolderBase {
  Host host;
  std::string name;
  void log_failure(const char* fn, const char* what) const noexcept {
    try {
      host.log(TX_LOG_ERROR, name, std::string(fn) + " threw: " + what);
    } catch (...) {
    }
  }
};

// Runs a function that has no error channel; an exception is logged.
template <class Body>
void guarded_void(const HolderBase* h, const char* fn, Body&& body) noexcept {
  try {
    body();
  } catch (const std::exception& e) {
    h->log_failure(fn, e.what());
  } catch (...) {
    h->log_failure(fn, "an unknown exception");
  }
}

// The plugin object a holder owns. Copying a holder copies everything but
// this (left empty): the copy function fills it with the plugin's own copy.
template <class Base>
class PluginPtr : public std::unique_ptr<Base> {
 public:
  PluginPtr() = default;
  PluginPtr(std::unique_ptr<Base> p) : std::unique_ptr<Base>(std::move(p)) {}  // NOLINT: implicit by design
  PluginPtr(const PluginPtr&) : std::unique_ptr<Base>() {}
  PluginPtr(PluginPtr&&) noexcept = default;
  PluginPtr& operator=(PluginPtr&&) noexcept = default;
  PluginPtr& operator=(const PluginPtr&) = delete;
  PluginPtr& operator=(std::unique_ptr<Base> p) {
    std::unique_ptr<Base>::operator=(std::move(p));
    return *this;
  }
};

template <class T, class Base>
std::unique_ptr<Base> copy_of(const Base& object) {
  if constexpr (TX_OVERRIDES(T, Base, clone)) {
    std::unique_ptr<Base> c = object.clone();
    if (!c) throw Error(TX_ERR_INTERNAL, "clone() returned no object");
    return c;
  } else {
    static_assert(std::is_copy_constructible_v<T>,
                  "a plugin class must be copy-constructible or override clone()");
    return std::make_unique<T>(static_cast<const T&>(object));
  }
}

// The vtable's destroy and copy, the same for every kind.
template <class Holder>
void destroy_holder(void* self) {
  auto* h = static_cast<Holder*>(self);
  guarded_void(h, "destroy", [&] { h->impl.reset(); });
  delete h;
}

template <class T, class Holder>
tx_status copy_holder(const void* self, void** out, tx_error* err) {
  return guarded(err, [&] {
    const auto* h = static_cast<const Holder*>(self);
    auto c = std::make_unique<Holder>(*h);  // all but the plugin object
    c->impl = copy_of<T>(*h->impl);
    *out = c.release();
  });
}

template <class Holder>
const void* holder_extension(const void* self, const char* id) noexcept {
  if (!self || !id) return nullptr;
  const auto* h = static_cast<const Holder*>(self);
  try {
    return h->impl->extension(id);
  } catch (const std::exception& e) {
    h->log_failure("get_extension", e.what());
    return nullptr;
  } catch (...) {
    return nullptr;
  }
}

inline void check_action(uint32_t action, uint32_t n, const std::string& who) {
  if (action >= n)
    throw InvalidArgument("action " + std::to_string(action) + " is out of range: '" + who +
                          "' has " + std::to_string(n) + " actions (0.." +
                          std::to_string(n ? n - 1 : 0) + ")");
}

inline void check_history(uint32_t given, uint32_t k) {
  if (given > k)
    throw InvalidArgument("history of " + std::to_string(given) +
                          " actions is longer than the model's k = " + std::to_string(k));
}

// ------------------------------------------------------------------ env --

struct EnvHolder : HolderBase {
  enum class Phase : uint8_t { before_reset, running, terminated, truncated };
  PluginPtr<Env> impl;
  EnvSpecMirror spec;
  Phase phase = Phase::before_reset;
  // What seed_experiences() last returned (valid until its next call); a
  // copy of the env starts without it, since seeds_c points into seeds.
  struct SeedBuffers {
    std::vector<Experience> seeds;
    std::vector<tx_experience> seeds_c;
    SeedBuffers() = default;
    SeedBuffers(const SeedBuffers&) {}
    SeedBuffers& operator=(const SeedBuffers&) = delete;
  } seed_buffers;

  void check_running(const char* fn) const {
    switch (phase) {
      case Phase::running: return;
      case Phase::before_reset:
        throw StateError(name + ": " + fn + " before the first reset");
      case Phase::terminated:
        throw StateError(name + ": " + fn + " after the episode terminated; call reset first");
      case Phase::truncated:
        throw StateError(name + ": " + fn + " after the episode was truncated; call reset first");
    }
  }
  void end_if_over(const StepResult& r) {
    if (r.terminated) phase = Phase::terminated;
    else if (r.truncated) phase = Phase::truncated;
  }
};

inline void write_step(tx_step_result* r, const StepResult& s) {
  if (!r) return;
  if (TX_HAS_FIELD(r, tx_step_result, reward)) r->reward = s.reward;
  if (TX_HAS_FIELD(r, tx_step_result, terminated)) r->terminated = s.terminated;
  if (TX_HAS_FIELD(r, tx_step_result, truncated)) r->truncated = s.truncated;
}

template <class T>
constexpr bool env_has_true_model() {
  constexpr bool count = TX_OVERRIDES(T, Env, true_model_outcomes);
  constexpr bool sample = TX_OVERRIDES(T, Env, sample_transitions);
  static_assert(count == sample, "an env with a true model overrides true_model_outcomes and sample_transitions together");
  return count;
}

// The SDK's own env extension (abi.h), then the class's.
template <class T>
const void* env_extension(const void* self, const char* id) noexcept {
  if (!self || !id) return nullptr;
  if constexpr (env_has_true_model<T>()) {
    if (std::strcmp(id, TX_ENV_EXT_TRUE_MODEL) == 0) {
      static const tx_env_true_model_ext ext = [] {
        tx_env_true_model_ext e{};
        e.struct_size = sizeof(e);
        e.max_outcomes = [](const void* instance) -> uint32_t {
          const auto* h = static_cast<const EnvHolder*>(instance);
          uint32_t n = 1;
          guarded_void(h, "max_outcomes", [&] { n = std::max<uint32_t>(1, h->impl->true_model_outcomes()); });
          return n;
        };
        e.sample_transitions = [](const void* instance, tx_rng* rng, uint32_t action, double* state,
                                  double* outcomes, uint32_t* count, tx_error* err) {
          return guarded(err, [&] {
            const auto* h = static_cast<const EnvHolder*>(instance);
            check_action(action, h->spec.spec().num_actions(), h->name);
            thread_local std::vector<double> out;
            out.clear();
            h->impl->sample_transitions(Rng::from(rng), action, state, out);
            const size_t width = h->spec.spec().num_features() + 3;
            const size_t n = out.size() / width;
            if (out.size() % width != 0 || n == 0 || n > h->impl->true_model_outcomes())
              throw Error(TX_ERR_INTERNAL, h->name + ": sample_transitions wrote " + std::to_string(out.size()) +
                                  " doubles, not 1.." + std::to_string(h->impl->true_model_outcomes()) +
                                  " outcomes of " + std::to_string(width));
            std::copy(out.begin(), out.end(), outcomes);
            *count = static_cast<uint32_t>(n);
          });
        };
        return e;
      }();
      return &ext;
    }
  }
  return holder_extension<EnvHolder>(self, id);
}

template <class T>
constexpr bool env_has_realtime() {
  constexpr bool start = TX_OVERRIDES(T, Env, realtime_start);
  constexpr bool submit = TX_OVERRIDES(T, Env, realtime_submit);
  constexpr bool wait = TX_OVERRIDES(T, Env, realtime_wait);
  static_assert(start == submit && submit == wait,
                "a real-time env overrides realtime_start, realtime_submit and realtime_wait together");
  return wait;
}

template <class T>
const tx_env_vtable* env_vtable() {
  static const tx_env_vtable vt = [] {
    tx_env_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = destroy_holder<EnvHolder>;
    v.copy = copy_holder<T, EnvHolder>;
    v.spec = [](const void* self) { return static_cast<const EnvHolder*>(self)->spec.c(); };
    v.reset = [](void* self, uint64_t seed, double* obs, tx_error* err) {
      return guarded(err, [&] {
        auto* h = static_cast<EnvHolder*>(self);
        h->impl->reset(seed, obs);
        h->phase = EnvHolder::Phase::running;
      });
    };
    v.step = [](void* self, uint32_t action, double* obs, tx_step_result* r, tx_error* err) {
      return guarded(err, [&] {
        auto* h = static_cast<EnvHolder*>(self);
        check_action(action, h->spec.spec().num_actions(), h->name);
        h->check_running("step");
        const StepResult s = h->impl->step(action, obs);
        h->end_if_over(s);
        write_step(r, s);
      });
    };
    v.seed_experiences = [](void* self, const tx_experience** out, uint32_t* count,
                            uint32_t* stride, tx_error* err) {
      return guarded(err, [&] {
        auto& b = static_cast<EnvHolder*>(self)->seed_buffers;
        b.seeds = static_cast<EnvHolder*>(self)->impl->seed_experiences();
        b.seeds_c = experiences_to_c(b.seeds);
        *out = b.seeds_c.data();
        *count = static_cast<uint32_t>(b.seeds_c.size());
        *stride = sizeof(tx_experience);
      });
    };
    if constexpr (env_has_realtime<T>()) {
      v.realtime_start = [](void* self, tx_error* err) {
        return guarded(err, [&] {
          auto* h = static_cast<EnvHolder*>(self);
          h->check_running("realtime_start");
          h->impl->realtime_start();
        });
      };
      v.realtime_submit = [](void* self, uint32_t action, tx_error* err) {
        return guarded(err, [&] {
          auto* h = static_cast<EnvHolder*>(self);
          check_action(action, h->spec.spec().num_actions(), h->name);
          h->impl->realtime_submit(action);
        });
      };
      v.realtime_wait = [](void* self, uint64_t timeout_ns, uint64_t* tick, double* obs,
                           tx_step_result* r, uint32_t* applied, uint8_t* ticked, tx_error* err) {
        return guarded(err, [&] {
          auto* h = static_cast<EnvHolder*>(self);
          StepResult s;
          uint64_t t = *tick;
          uint32_t a = 0;
          const bool ok = h->impl->realtime_wait(timeout_ns, t, obs, s, a);
          *ticked = ok ? 1 : 0;
          if (ok) {
            *tick = t;
            *applied = a;
            h->end_if_over(s);
            write_step(r, s);
          }
        });
      };
      v.realtime_stop = [](void* self) {
        auto* h = static_cast<EnvHolder*>(self);
        guarded_void(h, "realtime_stop", [&] { h->impl->realtime_stop(); });
      };
    }
    v.get_extension = env_extension<T>;
    return v;
  }();
  return &vt;
}

// -------------------------------------------------------------- learner --

struct LearnerHolder : HolderBase {
  PluginPtr<Learner> impl;
};

inline tx_status write_outcomes(const std::vector<tx_outcome>& d, tx_outcome* out, uint32_t cap,
                                uint32_t* count) {
  *count = static_cast<uint32_t>(d.size());
  if (d.size() > cap) return TX_ERR_BUFFER_TOO_SMALL;
  std::copy(d.begin(), d.end(), out);
  return TX_OK;
}

template <class T>
constexpr bool learner_is_ensemble() {
  constexpr bool members = TX_OVERRIDES(T, Learner, num_members);
  constexpr bool predict = TX_OVERRIDES(T, Learner, predict_member);
  static_assert(members == predict, "an ensemble learner overrides num_members and predict_member together");
  return members;
}

template <class T>
const tx_learner_vtable* learner_vtable() {
  static const tx_learner_vtable vt = [] {
    tx_learner_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = destroy_holder<LearnerHolder>;
    v.copy = copy_holder<T, LearnerHolder>;
    v.update = [](void* self, const double* in, const double* outs, uint32_t count, tx_error* err) {
      return guarded(err, [&] {
        if (count > 0 && (!in || !outs)) throw InvalidArgument("learner update: no inputs or outputs given");
        static_cast<LearnerHolder*>(self)->impl->update(in, outs, count);
      });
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
    if constexpr (learner_is_ensemble<T>()) {
      v.num_members = [](const void* self) -> uint32_t {
        const auto* h = static_cast<const LearnerHolder*>(self);
        uint32_t n = 1;
        guarded_void(h, "num_members", [&] { n = h->impl->num_members(); });
        return n;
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
    }
    v.get_extension = holder_extension<LearnerHolder>;
    return v;
  }();
  return &vt;
}

// ---------------------------------------------------------------- model --

struct ModelHolder : HolderBase {
  PluginPtr<Model> impl;
  uint32_t num_features = 0, num_actions = 0, history_length = 0;
};

template <class T>
constexpr bool model_has_members() {
  constexpr bool count = TX_OVERRIDES(T, Model, num_members);
  constexpr bool sample = TX_OVERRIDES(T, Model, sample_member);
  static_assert(count == sample, "a model with members overrides num_members and sample_member together");
  return count;
}

// The SDK's own model extensions (abi.h), then the class's.
template <class T>
const void* model_extension(const void* self, const char* id) noexcept {
  if (!self || !id) return nullptr;
  if constexpr (TX_OVERRIDES(T, Model, stats_provided)) {
    if (std::strcmp(id, TX_MODEL_EXT_STATS) == 0) {
      static const tx_model_stats_ext ext = [] {
        tx_model_stats_ext e{};
        e.struct_size = sizeof(e);
        e.provided = [](const void* instance) -> uint32_t {
          const auto* h = static_cast<const ModelHolder*>(instance);
          uint32_t bits = 0;
          guarded_void(h, "stats_provided", [&] { bits = h->impl->stats_provided(); });
          return bits;
        };
        return e;
      }();
      return &ext;
    }
  }
  if constexpr (model_has_members<T>()) {
    if (std::strcmp(id, TX_MODEL_EXT_MEMBERS) == 0) {
      static const tx_model_members_ext ext = [] {
        tx_model_members_ext e{};
        e.struct_size = sizeof(e);
        e.num_members = [](const void* instance) -> uint32_t {
          const auto* h = static_cast<const ModelHolder*>(instance);
          uint32_t n = 1;
          guarded_void(h, "num_members", [&] { n = h->impl->num_members(); });
          return n;
        };
        e.sample_member = [](const void* instance, uint32_t member, const double* s, const uint32_t* hist,
                             uint32_t hl, uint32_t a, tx_rng* rng, double* next, tx_model_sample* out,
                             uint8_t* known, tx_error* err) {
          return guarded(err, [&] {
            const auto* h = static_cast<const ModelHolder*>(instance);
            check_action(a, h->num_actions, h->name);
            check_history(hl, h->history_length);
            const uint32_t m = h->impl->num_members();
            if (member >= m)
              throw InvalidArgument("member " + std::to_string(member) + " is out of range: '" + h->name +
                                    "' has " + std::to_string(m) + " members");
            double r = 0;
            bool term = false;
            const bool ok = h->impl->sample_member(member, s, hist, hl, a, Rng::from(rng), next, r, term);
            *known = ok ? 1 : 0;
            if (ok) {
              if (TX_HAS_FIELD(out, tx_model_sample, reward)) out->reward = r;
              if (TX_HAS_FIELD(out, tx_model_sample, terminal)) out->terminal = term;
            }
          });
        };
        return e;
      }();
      return &ext;
    }
  }
  if constexpr (TX_OVERRIDES(T, Model, next_state_probability)) {
    if (std::strcmp(id, TX_MODEL_EXT_PROBABILITY) == 0) {
      static const tx_model_probability_ext ext = [] {
        tx_model_probability_ext e{};
        e.struct_size = sizeof(e);
        e.next_state_probability = [](const void* instance, const double* s, const uint32_t* hist, uint32_t hl,
                                      uint32_t a, const double* next, double* p, uint8_t* known, tx_error* err) {
          return guarded(err, [&] {
            const auto* h = static_cast<const ModelHolder*>(instance);
            check_action(a, h->num_actions, h->name);
            check_history(hl, h->history_length);
            double q = 0;
            const bool ok = h->impl->next_state_probability(s, hist, hl, a, next, q);
            *known = ok ? 1 : 0;
            if (ok) *p = q;
          });
        };
        return e;
      }();
      return &ext;
    }
  }
  return holder_extension<ModelHolder>(self, id);
}

template <class T>
const tx_model_vtable* model_vtable() {
  static const tx_model_vtable vt = [] {
    tx_model_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = destroy_holder<ModelHolder>;
    v.copy = copy_holder<T, ModelHolder>;
    v.update = [](void* self, const tx_experience* exps, uint32_t count, uint32_t stride,
                  tx_error* err) {
      return guarded(err, [&] {
        auto* h = static_cast<ModelHolder*>(self);
        if (count > 0 && !exps) throw InvalidArgument("model update: no experiences given");
        std::vector<Experience> batch;
        batch.reserve(count);
        for (uint32_t i = 0; i < count; ++i) {
          const tx_experience& e = *strided(exps, stride ? stride : sizeof(tx_experience), i);
          Experience x = experience_from_c(e, h->num_features);
          if (x.state.size() != h->num_features || x.next_state.size() != h->num_features)
            throw InvalidArgument("model update: experience " + std::to_string(i) + " has no state or next state");
          check_action(x.action, h->num_actions, h->name);
          check_history(static_cast<uint32_t>(x.history.size()), h->history_length);
          batch.push_back(std::move(x));
        }
        h->impl->update(batch);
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
    if constexpr (TX_OVERRIDES(T, Model, distribution)) {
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
        if (g == TX_OK && st == TX_ERR_UNSUPPORTED) write_error(err, "no distribution for this query");
        if (g == TX_OK && st == TX_ERR_BUFFER_TOO_SMALL) write_error(err, "outcome buffer too small");
        return g != TX_OK ? g : st;
      };
    }
    v.get_extension = model_extension<T>;
    return v;
  }();
  return &vt;
}

// -------------------------------------------------------------- planner --

struct PlannerHolder : HolderBase {
  PluginPtr<Planner> impl;
  uint32_t num_actions = 0, history_length = 0, num_features = 0;
};

// The SDK's planner extension (abi.h), then the class's.
template <class T>
const void* planner_extension(const void* self, const char* id) noexcept {
  if (!self || !id) return nullptr;
  if constexpr (TX_OVERRIDES(T, Planner, observe)) {
    if (std::strcmp(id, TX_PLANNER_EXT_OBSERVER) == 0) {
      static const tx_planner_observer_ext ext = [] {
        tx_planner_observer_ext e{};
        e.struct_size = sizeof(e);
        e.observe = [](void* instance, const tx_experience* x, tx_error* err) {
          return guarded(err, [&] {
            auto* h = static_cast<PlannerHolder*>(instance);
            if (!x) throw InvalidArgument("observe: no experience given");
            h->impl->observe(experience_from_c(*x, h->num_features));
          });
        };
        e.episode_end = [](void* instance) {
          auto* h = static_cast<PlannerHolder*>(instance);
          guarded_void(h, "episode_end", [&] { h->impl->episode_end(); });
        };
        return e;
      }();
      return &ext;
    }
  }
  return holder_extension<PlannerHolder>(self, id);
}

inline Budget budget_from_c(const tx_plan_budget* b) {
  Budget out;
  if (b) {
    if (TX_HAS_FIELD(b, tx_plan_budget, max_rollouts)) out.max_rollouts = b->max_rollouts;
    if (TX_HAS_FIELD(b, tx_plan_budget, deadline_ns)) out.deadline_ns = b->deadline_ns;
    if (TX_HAS_FIELD(b, tx_plan_budget, stop_data)) {
      out.should_stop = b->should_stop;
      out.stop_data = b->stop_data;
    }
  }
  if (out.max_rollouts == 0 && out.deadline_ns == 0 && out.should_stop == nullptr)
    throw InvalidArgument("plan: the budget sets no limit (max_rollouts, deadline_ns or should_stop)");
  return out;
}

template <class T>
const tx_planner_vtable* planner_vtable() {
  static const tx_planner_vtable vt = [] {
    tx_planner_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = destroy_holder<PlannerHolder>;
    v.copy = copy_holder<T, PlannerHolder>;
    v.plan = [](void* self, const tx_object* model, const tx_object* explorer, const double* s,
                const uint32_t* hist, uint32_t hl, const tx_plan_budget* budget, tx_rng* rng,
                uint64_t* rollouts, tx_error* err) {
      return guarded(err, [&] {
        auto* h = static_cast<PlannerHolder*>(self);
        if (!model || !model->instance) throw InvalidArgument("plan: no model given");
        check_history(hl, h->history_length);
        const Budget b = budget_from_c(budget);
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
    v.model_changed = [](void* self) {
      auto* h = static_cast<PlannerHolder*>(self);
      guarded_void(h, "model_changed", [&] { h->impl->model_changed(); });
    };
    v.get_extension = planner_extension<T>;
    return v;
  }();
  return &vt;
}

// ------------------------------------------------------------- explorer --

struct ExplorerHolder : HolderBase {
  PluginPtr<Explorer> impl;
  uint32_t num_features = 0;  // of the env's states (observe)
};

inline ModelStats stats_from_c(const tx_model_stats* c) {
  ModelStats s;
  if (!c) return s;
  s.members = TX_SPEC_FIELD(c, tx_model_stats, members, 1u);
  s.variance = TX_SPEC_FIELD(c, tx_model_stats, variance, 0.0);
  s.disagreement = TX_SPEC_FIELD(c, tx_model_stats, disagreement, 0.0);
  s.novelty = TX_SPEC_FIELD(c, tx_model_stats, novelty, 0.0);
  s.visits = TX_SPEC_FIELD(c, tx_model_stats, visits, 0.0);
  return s;
}

inline PlanningStep step_from_c(const tx_planning_step* c, ModelStats& stats) {
  PlanningStep st;
  if (!c) throw InvalidArgument("planning reward: no step given");
  st.state = TX_SPEC_FIELD(c, tx_planning_step, state, nullptr);
  st.history = TX_SPEC_FIELD(c, tx_planning_step, history, nullptr);
  st.history_length = TX_SPEC_FIELD(c, tx_planning_step, history_length, 0u);
  st.action = TX_SPEC_FIELD(c, tx_planning_step, action, 0u);
  st.next_state = TX_SPEC_FIELD(c, tx_planning_step, next_state, nullptr);
  st.reward = TX_SPEC_FIELD(c, tx_planning_step, reward, 0.0);
  st.terminal = TX_SPEC_FIELD(c, tx_planning_step, terminal, uint8_t{0}) != 0;
  const tx_model_stats* cs = TX_SPEC_FIELD(c, tx_planning_step, stats, nullptr);
  if (cs) {
    stats = stats_from_c(cs);
    st.stats = &stats;
  }
  if (!st.state || !st.next_state) throw InvalidArgument("planning reward: the step has no state or next state");
  return st;
}

inline void write_planning_reward(tx_planning_reward* out, const PlanningReward& r) {
  if (!out) throw InvalidArgument("planning reward: no output given");
  if (TX_HAS_FIELD(out, tx_planning_reward, task_weight)) out->task_weight = r.task_weight;
  if (TX_HAS_FIELD(out, tx_planning_reward, intrinsic)) out->intrinsic = r.intrinsic;
  if (TX_HAS_FIELD(out, tx_planning_reward, ends)) out->ends = r.ends ? 1 : 0;
}

template <class T>
constexpr bool explorer_has_objectives() {
  constexpr bool count = TX_OVERRIDES(T, Explorer, num_objectives);
  constexpr bool reward = TX_OVERRIDES(T, Explorer, objective_reward);
  constexpr bool act = TX_OVERRIDES(T, Explorer, act);
  static_assert(count == reward && reward == act,
                "an explorer with objectives overrides num_objectives, objective_reward and act together");
  return count;
}

// The SDK's own explorer extensions (abi.h), then the class's.
template <class T>
const void* explorer_extension(const void* self, const char* id) noexcept {
  if (!self || !id) return nullptr;
  if constexpr (TX_OVERRIDES(T, Explorer, planning_reward)) {
    if (std::strcmp(id, TX_EXPLORER_EXT_PLANNING_REWARD) == 0) {
      static const tx_explorer_planning_reward_ext ext = [] {
        tx_explorer_planning_reward_ext e{};
        e.struct_size = sizeof(e);
        e.stats_needed = [](const void* instance) -> uint32_t {
          const auto* h = static_cast<const ExplorerHolder*>(instance);
          uint32_t bits = 0;
          guarded_void(h, "stats_needed", [&] { bits = h->impl->stats_needed(); });
          return bits;
        };
        e.reward = [](const void* instance, const tx_planning_step* step, tx_planning_reward* out, tx_error* err) {
          return guarded(err, [&] {
            ModelStats stats;
            const PlanningStep st = step_from_c(step, stats);
            write_planning_reward(out, static_cast<const ExplorerHolder*>(instance)->impl->planning_reward(st));
          });
        };
        return e;
      }();
      return &ext;
    }
  }
  if constexpr (explorer_has_objectives<T>()) {
    if (std::strcmp(id, TX_EXPLORER_EXT_OBJECTIVES) == 0) {
      static const tx_explorer_objectives_ext ext = [] {
        tx_explorer_objectives_ext e{};
        e.struct_size = sizeof(e);
        e.num_objectives = [](const void* instance) -> uint32_t {
          const auto* h = static_cast<const ExplorerHolder*>(instance);
          uint32_t n = 1;
          guarded_void(h, "num_objectives", [&] { n = h->impl->num_objectives(); });
          return n;
        };
        e.stats_needed = [](const void* instance, uint32_t objective) -> uint32_t {
          const auto* h = static_cast<const ExplorerHolder*>(instance);
          uint32_t bits = 0;
          guarded_void(h, "objective_stats_needed", [&] { bits = h->impl->objective_stats_needed(objective); });
          return bits;
        };
        e.reward = [](const void* instance, uint32_t objective, const tx_planning_step* step,
                      tx_planning_reward* out, tx_error* err) {
          return guarded(err, [&] {
            const auto* h = static_cast<const ExplorerHolder*>(instance);
            const uint32_t k = h->impl->num_objectives();
            if (objective >= k)
              throw InvalidArgument("objective " + std::to_string(objective) + " is out of range: '" + h->name +
                                    "' has " + std::to_string(k));
            ModelStats stats;
            const PlanningStep st = step_from_c(step, stats);
            write_planning_reward(out, h->impl->objective_reward(objective, st));
          });
        };
        e.act = [](void* instance, const double* state, const double* values, uint32_t k, uint32_t n,
                   tx_rng* rng, uint32_t* action, tx_error* err) {
          return guarded(err, [&] {
            auto* h = static_cast<ExplorerHolder*>(instance);
            if (n == 0) throw InvalidArgument("act: no actions");
            if (k != h->impl->num_objectives())
              throw InvalidArgument("act: values of " + std::to_string(k) + " objectives given, '" + h->name +
                                    "' has " + std::to_string(h->impl->num_objectives()));
            const uint32_t a = h->impl->act(state, values, k, n, Rng::from(rng));
            check_action(a, n, h->name + " (act)");
            *action = a;
          });
        };
        return e;
      }();
      return &ext;
    }
  }
  if constexpr (TX_OVERRIDES(T, Explorer, observe)) {
    if (std::strcmp(id, TX_EXPLORER_EXT_OBSERVER) == 0) {
      static const tx_explorer_observer_ext ext = [] {
        tx_explorer_observer_ext e{};
        e.struct_size = sizeof(e);
        e.observe = [](void* instance, const tx_experience* x, tx_error* err) {
          return guarded(err, [&] {
            auto* h = static_cast<ExplorerHolder*>(instance);
            if (!x) throw InvalidArgument("observe: no experience given");
            h->impl->observe(experience_from_c(*x, h->num_features));
          });
        };
        return e;
      }();
      return &ext;
    }
  }
  if constexpr (TX_OVERRIDES(T, Explorer, observe_prediction_error)) {
    if (std::strcmp(id, TX_EXPLORER_EXT_PREDICTION_ERROR) == 0) {
      static const tx_explorer_prediction_error_ext ext = [] {
        tx_explorer_prediction_error_ext e{};
        e.struct_size = sizeof(e);
        e.wanted = [](const void* instance) -> uint8_t {
          return static_cast<const ExplorerHolder*>(instance)->impl->wants_prediction_errors() ? 1 : 0;
        };
        e.observe_error = [](void* instance, const tx_experience* x, double error, tx_error* err) {
          return guarded(err, [&] {
            auto* h = static_cast<ExplorerHolder*>(instance);
            if (!x) throw InvalidArgument("observe_error: no experience given");
            if (!(error >= 0 && error <= 1))
              throw InvalidArgument("observe_error: the error " + std::to_string(error) + " is not in [0, 1]");
            h->impl->observe_prediction_error(experience_from_c(*x, h->num_features), error);
          });
        };
        return e;
      }();
      return &ext;
    }
  }
  if constexpr (TX_OVERRIDES(T, Explorer, model_view)) {
    if (std::strcmp(id, TX_EXPLORER_EXT_MODEL_VIEW) == 0) {
      static const tx_explorer_model_view_ext ext = [] {
        tx_explorer_model_view_ext e{};
        e.struct_size = sizeof(e);
        e.kind = [](const void* instance) -> uint32_t {
          const auto* h = static_cast<const ExplorerHolder*>(instance);
          uint32_t k = TX_MODEL_VIEW_AGGREGATE;
          guarded_void(h, "model_view", [&] { k = h->impl->model_view(); });
          return k;
        };
        e.member = [](const void* instance, uint32_t members, uint32_t* member, tx_error* err) {
          return guarded(err, [&] {
            const auto* h = static_cast<const ExplorerHolder*>(instance);
            if (members == 0) throw InvalidArgument("view member: a model without members");
            const uint32_t m = h->impl->view_member(members);
            if (m >= members)
              throw Error(TX_ERR_INTERNAL, "view_member() returned " + std::to_string(m) + " of " +
                                               std::to_string(members) + " members");
            *member = m;
          });
        };
        return e;
      }();
      return &ext;
    }
  }
  return holder_extension<ExplorerHolder>(self, id);
}

template <class T>
const tx_explorer_vtable* explorer_vtable() {
  static const tx_explorer_vtable vt = [] {
    tx_explorer_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = destroy_holder<ExplorerHolder>;
    v.copy = copy_holder<T, ExplorerHolder>;
    v.choose = [](const void* self, const double* s, const double* values, uint32_t n,
                  tx_rng* rng, uint32_t* action, tx_error* err) {
      return guarded(err, [&] {
        if (n == 0) throw InvalidArgument("choose: no actions");
        *action = static_cast<const ExplorerHolder*>(self)->impl->choose(s, values, n, Rng::from(rng));
      });
    };
    if constexpr (TX_OVERRIDES(T, Explorer, planning_bonus)) {
      v.planning_bonus = [](const void* self, const tx_model_stats* st, double* bonus,
                            tx_error* err) {
        tx_status unsupported = TX_OK;
        const tx_status g = guarded(err, [&] {
          const auto* h = static_cast<const ExplorerHolder*>(self);
          if (!h->impl->has_planning_bonus()) {
            unsupported = TX_ERR_UNSUPPORTED;
            return;
          }
          if (!st || !bonus) throw InvalidArgument("planning_bonus: no statistics or output given");
          *bonus = h->impl->planning_bonus(stats_from_c(st));
        });
        if (g == TX_OK && unsupported != TX_OK) {
          write_error(err, "explorer adds no planning bonus");
          return unsupported;
        }
        return g;
      };
    }
    if constexpr (TX_OVERRIDES(T, Explorer, episode_end)) {
      v.episode_end = [](void* self, double ret) {
        auto* h = static_cast<ExplorerHolder*>(self);
        guarded_void(h, "episode_end", [&] { h->impl->episode_end(ret); });
      };
    }
    v.get_extension = explorer_extension<T>;
    return v;
  }();
  return &vt;
}

template <class T>
const void* vtable_of() {
  constexpr tx_kind kind = kind_of<T>();
  if constexpr (kind == TX_KIND_ENV) return env_vtable<T>();
  else if constexpr (kind == TX_KIND_LEARNER) return learner_vtable<T>();
  else if constexpr (kind == TX_KIND_MODEL) return model_vtable<T>();
  else if constexpr (kind == TX_KIND_PLANNER) return planner_vtable<T>();
  else return explorer_vtable<T>();
}

// The features a class offers by what it overrides, then its own.
template <class T>
std::vector<std::string> features_of(const Info& info) {
  std::vector<std::string> f;
  constexpr tx_kind kind = kind_of<T>();
  if constexpr (kind == TX_KIND_ENV) {
    if constexpr (env_has_realtime<T>()) f.push_back(TX_FEATURE_ENV_REALTIME);
  } else if constexpr (kind == TX_KIND_LEARNER) {
    if constexpr (learner_is_ensemble<T>()) f.push_back(TX_FEATURE_LEARNER_ENSEMBLE);
    for (const auto& p : info.params)
      if (p.name == "feature_drop" && p.type == TX_PARAM_REAL) f.push_back(TX_FEATURE_LEARNER_FEATURE_DROP);
  } else if constexpr (kind == TX_KIND_MODEL) {
    if constexpr (TX_OVERRIDES(T, Model, distribution)) f.push_back(TX_FEATURE_MODEL_DISTRIBUTION);
  } else if constexpr (kind == TX_KIND_EXPLORER) {
    if constexpr (TX_OVERRIDES(T, Explorer, planning_bonus)) f.push_back(TX_FEATURE_EXPLORER_PLANNING_BONUS);
    if constexpr (TX_OVERRIDES(T, Explorer, episode_end)) f.push_back(TX_FEATURE_EXPLORER_EPISODE_END);
  }
  for (const auto& own : info.features)
    if (std::find(f.begin(), f.end(), own) == f.end()) f.push_back(own);
  return f;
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
    auto fill = [&](HolderBase& h) {
      h.host = ctx.host();
      h.name = name_of<T>();
    };
    constexpr tx_kind kind = kind_of<T>();
    if constexpr (kind == TX_KIND_ENV) {
      auto h = std::make_unique<EnvHolder>();
      fill(*h);
      EnvSpec spec = impl->spec();
      if (spec.name.empty()) spec.name = name_of<T>();
      h->spec.assign(spec);
      h->impl = std::move(impl);
      *out = h.release();
    } else if constexpr (kind == TX_KIND_LEARNER) {
      auto h = std::make_unique<LearnerHolder>();
      fill(*h);
      h->impl = std::move(impl);
      *out = h.release();
    } else if constexpr (kind == TX_KIND_MODEL) {
      const EnvSpec& e = ctx.env();
      auto h = std::make_unique<ModelHolder>();
      fill(*h);
      h->impl = std::move(impl);
      h->num_features = e.num_features();
      h->num_actions = e.num_actions();
      h->history_length = ctx.history_length();
      *out = h.release();
    } else if constexpr (kind == TX_KIND_PLANNER) {
      auto h = std::make_unique<PlannerHolder>();
      fill(*h);
      h->impl = std::move(impl);
      h->num_actions = ctx.env().num_actions();
      h->num_features = ctx.env().num_features();
      h->history_length = ctx.history_length();
      *out = h.release();
    } else {
      auto h = std::make_unique<ExplorerHolder>();
      fill(*h);
      h->impl = std::move(impl);
      h->num_features = ctx.has_env() ? ctx.env().num_features() : 0;
      *out = h.release();
    }
  });
}

template <class T>
using holder_of = std::conditional_t<
    kind_of<T>() == TX_KIND_ENV, EnvHolder,
    std::conditional_t<kind_of<T>() == TX_KIND_LEARNER, LearnerHolder,
                       std::conditional_t<kind_of<T>() == TX_KIND_MODEL, ModelHolder,
                                          std::conditional_t<kind_of<T>() == TX_KIND_PLANNER, PlannerHolder,
                                                             ExplorerHolder>>>>;

}  // namespace detail

// The object behind an ABI instance of class T, for the functions of an
// extension struct that T::extension() hands out.
template <class T>
T& plugin_of(void* instance) {
  return static_cast<T&>(*static_cast<detail::holder_of<T>*>(instance)->impl);
}
template <class T>
const T& plugin_of(const void* instance) {
  return static_cast<const T&>(*static_cast<const detail::holder_of<T>*>(instance)->impl);
}

}  // namespace tx
