// The base class of each plugin kind. A plugin class derives from one, has a
// constructor taking `const tx::Context&` and a `static tx::Info info()`.
//
// Copies: the SDK copies a plugin object with its class's copy constructor;
// a class that cannot be copy-constructed overrides clone() instead.
// Optional functions (marked below) are offered to the host only when the
// class overrides them: the SDK leaves the vtable pointer NULL otherwise, so
// "absent" really means absent (abi.h).
// Extensions: override extension(id) to answer get_extension; the functions
// of an extension struct receive the ABI instance, which
// tx::plugin_of<YourClass>(instance) turns back into your object.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "texplore/abi.h"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/handles.hpp"
#include "texplore/sdk/rng.hpp"
#include "texplore/sdk/spec.hpp"

namespace tx {

class Env {
 public:
  virtual ~Env() = default;
  // Only for classes without a copy constructor (see above).
  virtual std::unique_ptr<Env> clone() const { return nullptr; }
  // Must not change over the object's lifetime. An empty name is filled in
  // with the plugin's name.
  virtual EnvSpec spec() const = 0;
  virtual void reset(uint64_t seed, double* observation) = 0;
  // `action` is already checked to be < spec().actions.size(), and the SDK
  // refuses steps before the first reset and after the episode ended.
  virtual StepResult step(uint32_t action, double* observation) = 0;
  virtual std::vector<Experience> seed_experiences() { return {}; }
  // Optional, all four together (and spec().has_realtime): real time.
  virtual void realtime_start() { throw Unsupported("this environment has no real-time mode"); }
  virtual void realtime_submit(uint32_t) { throw Unsupported("this environment has no real-time mode"); }
  virtual bool realtime_wait(uint64_t /*timeout_ns*/, uint64_t& /*tick*/, double* /*observation*/,
                             StepResult& /*result*/, uint32_t& /*applied_action*/) {
    throw Unsupported("this environment has no real-time mode");
  }
  virtual void realtime_stop() {}
  // Optional, together (TX_ENV_EXT_TRUE_MODEL): the domain's own dynamics.
  // true_model_outcomes(): the most outcomes sample_transitions appends;
  // fixed. sample_transitions: draw a state of the domain with `rng` (by the
  // env's own measure, not touching the episode), write its observation to
  // `state` and append (num_features + 3) doubles per outcome (probability,
  // reward, terminal, s'...) of the next observation after `action` to
  // `outcomes`. `action` is already checked.
  virtual uint32_t true_model_outcomes() const { return 0; }
  virtual void sample_transitions(Rng& /*rng*/, uint32_t /*action*/, double* /*state*/,
                                  std::vector<double>& /*outcomes*/) const {
    throw Unsupported("this environment offers no true model");
  }
  virtual const void* extension(const char* /*id*/) const { return nullptr; }
};

class Learner {
 public:
  virtual ~Learner() = default;
  virtual std::unique_ptr<Learner> clone() const { return nullptr; }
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
  // Optional, together (an ensemble: forests, DECORATE, ...).
  virtual uint32_t num_members() const { return 1; }
  virtual void predict_member(uint32_t member, const double* input,
                              std::vector<tx_outcome>& out) const {
    if (member != 0) throw InvalidArgument("member index out of range");
    predict(input, out);
  }
  virtual const void* extension(const char* /*id*/) const { return nullptr; }
};

class Model {
 public:
  virtual ~Model() = default;
  virtual std::unique_ptr<Model> clone() const { return nullptr; }
  virtual void update(const std::vector<Experience>& experiences) = 0;
  // False when the model cannot predict (s, h, a) yet.
  virtual bool sample(const double* state, const uint32_t* history, uint32_t history_length,
                      uint32_t action, Rng& rng, double* next_state, double& reward,
                      bool& terminal) const = 0;
  virtual ModelStats stats(const double* /*state*/, const uint32_t* /*history*/,
                           uint32_t /*history_length*/, uint32_t /*action*/) const {
    return {};
  }
  // Optional, the exact distribution: append (num_features + 3) doubles per
  // outcome (probability, reward, terminal, s'...) to `out`. Return false when
  // it is not available for this query.
  virtual bool distribution(const double* /*state*/, const uint32_t* /*history*/,
                            uint32_t /*history_length*/, uint32_t /*action*/,
                            std::vector<double>& /*out*/) const {
    return false;
  }
  // Optional (TX_MODEL_EXT_STATS): the TX_STATS_* bits stats() fills with
  // meaningful values for this object; must not change over its lifetime.
  virtual uint32_t stats_provided() const { return 0; }
  // Optional, together (TX_MODEL_EXT_MEMBERS): the hypotheses of an ensemble
  // model, one at a time. `member` is already checked to be < num_members().
  virtual uint32_t num_members() const { return 1; }
  virtual bool sample_member(uint32_t /*member*/, const double* /*state*/, const uint32_t* /*history*/,
                             uint32_t /*history_length*/, uint32_t /*action*/, Rng& /*rng*/,
                             double* /*next_state*/, double& /*reward*/, bool& /*terminal*/) const {
    throw Unsupported("this model offers no members");
  }
  // Optional (TX_MODEL_EXT_PROBABILITY): the probability of the next state
  // `next_state` for (s, h, a), whatever the reward and terminal flag;
  // false when the model cannot predict (s, h, a) yet.
  virtual bool next_state_probability(const double* /*state*/, const uint32_t* /*history*/,
                                      uint32_t /*history_length*/, uint32_t /*action*/,
                                      const double* /*next_state*/, double& /*probability*/) const {
    throw Unsupported("this model offers no next-state probabilities");
  }
  virtual const void* extension(const char* /*id*/) const { return nullptr; }
};

struct Budget {
  uint64_t max_rollouts = 0;  // 0 = unlimited
  uint64_t deadline_ns = 0;   // 0 = none (on Host::now_ns)
  uint8_t (*should_stop)(void*) = nullptr;
  void* stop_data = nullptr;
  // True once the caller asked the call to end (the stop condition).
  bool stop_requested() const { return should_stop && should_stop(stop_data) != 0; }
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::unique_ptr<Planner> clone() const { return nullptr; }
  // May be called from several threads at once. Returns the work done. An
  // anytime planner checks budget.stop_requested() between rollouts.
  virtual uint64_t plan(const ModelRef& model, const ExplorerRef& explorer, const double* state,
                        const uint32_t* history, uint32_t history_length, const Budget& budget,
                        Rng& rng) = 0;
  virtual void action_values(const double* state, const uint32_t* history,
                             uint32_t history_length, double* values) const = 0;
  virtual void model_changed() {}
  // Optional (abi.h TX_PLANNER_EXT_OBSERVER, offered only when overridden):
  // every real experience, and the end of each episode, for a planner that
  // learns from them directly (model-free). [any]: may run while plan() does.
  virtual void observe(const Experience& /*experience*/) {}
  virtual void episode_end() {}
  virtual const void* extension(const char* /*id*/) const { return nullptr; }
};

class Explorer {
 public:
  virtual ~Explorer() = default;
  virtual std::unique_ptr<Explorer> clone() const { return nullptr; }
  virtual uint32_t choose(const double* state, const double* values, uint32_t num_actions,
                          Rng& rng) const = 0;
  // Optional: the reward bonus added during planning. has_planning_bonus()
  // may turn an overridden bonus off at run time (e.g. a weight of 0).
  virtual bool has_planning_bonus() const { return true; }
  virtual double planning_bonus(const ModelStats& /*stats*/) const { return 0.0; }
  // Optional: feedback at the end of an episode (never concurrent with choose
  // or planning_bonus).
  virtual void episode_end(double /*episode_return*/) {}

  // The targeted-exploration extensions (abi.h). Each is offered only when
  // the class overrides it.
  // Optional (TX_EXPLORER_EXT_PLANNING_REWARD): the reward a planner plans on
  // for a simulated step, in place of planning_bonus; stats_needed() names
  // the statistics it reads from step.stats (null when it names none).
  virtual PlanningReward planning_reward(const PlanningStep& /*step*/) const { return {}; }
  virtual uint32_t stats_needed() const { return 0; }
  // Optional, together (TX_EXPLORER_EXT_OBJECTIVES): several value functions,
  // each planned on its own reward; act() chooses from all of them
  // (values[objective * num_actions + a]). act() and observe() are [act]:
  // called by the acting thread only, possibly while planning threads call
  // the const functions, so what those read must be synchronised.
  virtual uint32_t num_objectives() const { return 1; }
  virtual uint32_t objective_stats_needed(uint32_t /*objective*/) const { return stats_needed(); }
  virtual PlanningReward objective_reward(uint32_t /*objective*/, const PlanningStep& step) const {
    return planning_reward(step);
  }
  virtual uint32_t act(const double* state, const double* values, uint32_t /*num_objectives*/,
                       uint32_t num_actions, Rng& rng) {
    return choose(state, values, num_actions, rng);
  }
  // Optional (TX_EXPLORER_EXT_OBSERVER): every real experience.
  virtual void observe(const Experience& /*experience*/) {}
  // Optional (TX_EXPLORER_EXT_PREDICTION_ERROR, ABI 1.5): every real
  // experience with the model's error on it before it learned from it,
  // 1 - P_model(next_state | state, history, action), in [0, 1]; [act],
  // called right before observe().
  virtual void observe_prediction_error(const Experience& /*experience*/, double /*error*/) {}
  // With observe_prediction_error: whether this object wants the errors
  // (fixed; e.g. an explorer forwarding them to the explorers it holds).
  virtual bool wants_prediction_errors() const { return true; }
  // Optional, together (TX_EXPLORER_EXT_MODEL_VIEW): the view of the model to
  // plan on (a tx_model_view_kind, fixed) and, for TX_MODEL_VIEW_MEMBER, the
  // member now (< num_members; it may change only in episode_end).
  virtual uint32_t model_view() const { return TX_MODEL_VIEW_AGGREGATE; }
  virtual uint32_t view_member(uint32_t /*num_members*/) const { return 0; }
  virtual const void* extension(const char* /*id*/) const { return nullptr; }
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

}  // namespace tx
