#include "exploration_planning.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "model_probability.hpp"
#include "texplore/sdk/error.hpp"

namespace texplore::detail {

// ------------------------------------------------------------------------
// An objective's explorer: its planning reward is objective j's.

struct ExplorationPlanning::ObjectiveView {
  tx_object object{};
  const tx_object* explorer = nullptr;
  const tx_explorer_objectives_ext* ext = nullptr;
  uint32_t objective = 0;
};

namespace {

using ObjectiveView = ExplorationPlanning::ObjectiveView;

const ObjectiveView& objective_of(const void* self) { return *static_cast<const ObjectiveView*>(self); }

const tx_explorer_planning_reward_ext* objective_reward_ext() {
  static const tx_explorer_planning_reward_ext ext = [] {
    tx_explorer_planning_reward_ext e{};
    e.struct_size = sizeof(e);
    e.stats_needed = [](const void* self) -> uint32_t {
      const ObjectiveView& v = objective_of(self);
      return v.ext->stats_needed(v.explorer->instance, v.objective);
    };
    e.reward = [](const void* self, const tx_planning_step* step, tx_planning_reward* out, tx_error* err) {
      const ObjectiveView& v = objective_of(self);
      return v.ext->reward(v.explorer->instance, v.objective, step, out, err);
    };
    return e;
  }();
  return &ext;
}

const tx_explorer_vtable* objective_vtable() {
  static const tx_explorer_vtable vt = [] {
    tx_explorer_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = [](void*) {};  // owned by ExplorationPlanning
    v.copy = [](const void*, void**, tx_error* err) {
      tx::detail::write_error(err, "an objective's explorer view cannot be copied");
      return TX_ERR_UNSUPPORTED;
    };
    v.choose = [](const void* self, const double* state, const double* values, uint32_t n, tx_rng* rng,
                  uint32_t* action, tx_error* err) {
      const ObjectiveView& o = objective_of(self);
      const auto* real = static_cast<const tx_explorer_vtable*>(o.explorer->vtable);
      return real->choose(o.explorer->instance, state, values, n, rng, action, err);
    };
    v.get_extension = [](const void*, const char* id) -> const void* {
      return id && std::strcmp(id, TX_EXPLORER_EXT_PLANNING_REWARD) == 0 ? objective_reward_ext() : nullptr;
    };
    return v;
  }();
  return &vt;
}

}  // namespace

// ------------------------------------------------------------------------
// A model view: one member, or every member as its own actions.

struct ExplorationPlanning::ModelView {
  const tx_object* model = nullptr;
  const tx_model_members_ext* members = nullptr;
  uint32_t kind = TX_MODEL_VIEW_MEMBER;
  uint32_t member = 0;
  uint32_t num_actions = 0;  // the env's
};

namespace {

using ModelView = ExplorationPlanning::ModelView;

const ModelView& view_of(const void* self) { return *static_cast<const ModelView*>(self); }

// The member and the env action a planning action stands for, and the
// history with every planning action read as its env action.
struct Query {
  uint32_t member, action;
  const uint32_t* history;
};

Query query_of(const ModelView& v, const uint32_t* history, uint32_t hl, uint32_t action) {
  if (v.kind == TX_MODEL_VIEW_MEMBER) return {v.member, action, history};
  thread_local std::vector<uint32_t> h;
  h.assign(history, history + hl);
  for (auto& a : h) a %= v.num_actions;
  return {action / v.num_actions, action % v.num_actions, h.data()};
}

const tx_model_vtable* view_vtable() {
  static const tx_model_vtable vt = [] {
    tx_model_vtable v{};
    v.struct_size = sizeof(v);
    v.destroy = [](void*) {};  // lives on the planning call's stack
    v.copy = [](const void*, void**, tx_error* err) {
      tx::detail::write_error(err, "a model view cannot be copied");
      return TX_ERR_UNSUPPORTED;
    };
    v.update = [](void*, const tx_experience*, uint32_t, uint32_t, tx_error* err) {
      tx::detail::write_error(err, "a model view is planned on, not trained");
      return TX_ERR_STATE;
    };
    v.sample = [](const void* self, const double* s, const uint32_t* h, uint32_t hl, uint32_t a, tx_rng* rng,
                  double* next, tx_model_sample* out, uint8_t* known, tx_error* err) {
      const ModelView& mv = view_of(self);
      const Query q = query_of(mv, h, hl, a);
      return mv.members->sample_member(mv.model->instance, q.member, s, q.history, hl, q.action, rng, next, out,
                                       known, err);
    };
    v.stats = [](const void* self, const double* s, const uint32_t* h, uint32_t hl, uint32_t a,
                 tx_model_stats* out, tx_error* err) {
      const ModelView& mv = view_of(self);
      const Query q = query_of(mv, h, hl, a);
      const auto* real = static_cast<const tx_model_vtable*>(mv.model->vtable);
      return real->stats(mv.model->instance, s, q.history, hl, q.action, out, err);
    };
    v.get_extension = [](const void*, const char*) -> const void* { return nullptr; };
    return v;
  }();
  return &vt;
}

}  // namespace

// ------------------------------------------------------------------------

ExplorationPlanning::ExplorationPlanning(const Agent& agent, CallBoard* board)
    : agent_(agent), board_(board), explorer_(agent.explorer) {
  planners_.emplace_back(agent.planner);
  for (const auto& p : agent.objective_planners) planners_.emplace_back(p);
  for (const auto& p : planners_)
    if (p.observer_ext()) observing_.push_back(p);
  num_actions_ = agent.spec.num_actions();
  planning_actions_ = agent.planning_spec_c.spec().num_actions();
  if (const auto* ext = explorer_.objectives_ext()) {
    acts_ = true;
    for (uint32_t j = 0; j < planners_.size(); ++j) {
      auto v = std::make_unique<ObjectiveView>();
      v->explorer = agent.explorer.c();
      v->ext = ext;
      v->objective = j;
      v->object.struct_size = sizeof(tx_object);
      v->object.kind = TX_KIND_EXPLORER;
      v->object.vtable = objective_vtable();
      v->object.instance = v.get();
      objective_views_.push_back(std::move(v));
    }
  }
  view_kind_ = explorer_.view_kind();
  wants_errors_ = explorer_.wants_prediction_errors();
  if (view_kind_ != TX_MODEL_VIEW_AGGREGATE) members_ = tx::ModelRef(agent.model).num_members();
  raw_.resize(planning_actions_);
  values_.resize(static_cast<size_t>(planners_.size()) * num_actions_);
}

ExplorationPlanning::~ExplorationPlanning() = default;

uint64_t ExplorationPlanning::plan(const tx_object* model, const std::vector<double>& s,
                                   const std::vector<uint32_t>& h, uint64_t max_rollouts, uint64_t deadline_ns,
                                   uint64_t now_ns, tx::Rng& rng, uint32_t slot, uint64_t budget_ns,
                                   uint8_t (*should_stop)(void*), void* stop_data) const {
  ModelView view;
  tx_object view_object{};
  const tx_object* target = model;
  if (view_kind_ != TX_MODEL_VIEW_AGGREGATE) {
    view.model = model;
    view.members = tx::ModelRef(model).members();
    view.kind = view_kind_;
    view.num_actions = num_actions_;
    if (view_kind_ == TX_MODEL_VIEW_MEMBER) {
      const CallScope w(board_, slot, PluginCall::explorer_view_member);
      view.member = explorer_.view_member(members_);
    }
    view_object.struct_size = sizeof(view_object);
    view_object.kind = TX_KIND_MODEL;
    view_object.vtable = view_vtable();
    view_object.instance = &view;
    target = &view_object;
  }
  const uint32_t hl = static_cast<uint32_t>(h.size());
  const uint64_t k = planners_.size();
  uint64_t done = 0;
  for (uint64_t j = 0; j < k; ++j) {
    // Objective j may plan until its share of the time is used up.
    const uint64_t deadline =
        deadline_ns == 0 || deadline_ns <= now_ns ? deadline_ns : now_ns + (deadline_ns - now_ns) * (j + 1) / k;
    const tx_object* explorer = acts_ ? &objective_views_[j]->object : agent_.explorer.c();
    const CallScope w(board_, slot, PluginCall::planner_plan, budget_ns);
    done += planners_[j].plan(target, explorer, s.data(), h.data(), hl, max_rollouts, deadline, rng, should_stop,
                              stop_data);
  }
  return done;
}

void ExplorationPlanning::model_changed(uint32_t slot) const {
  const CallScope w(board_, slot, PluginCall::planner_model_changed);
  for (const auto& p : planners_) p.model_changed();
}

uint32_t ExplorationPlanning::choose(const std::vector<double>& s, const std::vector<uint32_t>& h, tx::Rng& rng) {
  const uint32_t hl = static_cast<uint32_t>(h.size());
  for (size_t j = 0; j < planners_.size(); ++j) {
    double* q = &values_[j * num_actions_];
    const CallScope w(board_, kActSlot, PluginCall::planner_action_values);
    if (view_kind_ != TX_MODEL_VIEW_OPTIMISTIC) {
      planners_[j].action_values(s.data(), h.data(), hl, q);
      continue;
    }
    // Eq. 10: Q(s, a) = max over members i of Q_i(s, a).
    planners_[j].action_values(s.data(), h.data(), hl, raw_.data());
    for (uint32_t a = 0; a < num_actions_; ++a) {
      q[a] = raw_[a];
      for (uint32_t i = 1; i < members_; ++i) q[a] = std::max(q[a], raw_[i * num_actions_ + a]);
    }
  }
  if (acts_) {
    const CallScope w(board_, kActSlot, PluginCall::explorer_act);
    return explorer_.act(s.data(), values_.data(), static_cast<uint32_t>(planners_.size()), num_actions_, rng);
  }
  const CallScope w(board_, kActSlot, PluginCall::explorer_choose);
  return explorer_.choose(s.data(), values_.data(), num_actions_, rng);
}

void ExplorationPlanning::observe(const tx::Experience& e, const tx_object* model) const {
  if (wants_errors_ && model) {
    const double error = prediction_error(tx::ModelRef(model), e, distribution_buf_);
    const CallScope w(board_, kActSlot, PluginCall::explorer_observe);
    explorer_.observe_prediction_error(e, error);
  }
  {
    const CallScope w(board_, kActSlot, PluginCall::explorer_observe);
    explorer_.observe(e);
  }
  // A model-free planner's own update (TX_PLANNER_EXT_OBSERVER).
  for (const auto& p : observing_) {
    const CallScope w(board_, kActSlot, PluginCall::planner_observe);
    p.observe(e);
  }
}

void ExplorationPlanning::learn_seeds(const std::vector<tx::Experience>& seeds) const {
  for (const auto& p : observing_) {
    for (const auto& e : seeds) {
      {
        const CallScope w(board_, kActSlot, PluginCall::planner_observe);
        p.observe(e);
      }
      const CallScope w(board_, kActSlot, PluginCall::planner_episode_end);
      p.episode_end();
    }
  }
}

void ExplorationPlanning::episode_end(double episode_return) const {
  {
    const CallScope w(board_, kActSlot, PluginCall::explorer_episode_end);
    explorer_.episode_end(episode_return);
  }
  for (const auto& p : observing_) {
    const CallScope w(board_, kActSlot, PluginCall::planner_episode_end);
    p.episode_end();
  }
  // The next episode may plan on another member: the values are about the
  // old one, which UCT-RESET makes the planner revisit.
  if (view_kind_ == TX_MODEL_VIEW_MEMBER) model_changed(kActSlot);
}

std::vector<std::string> ExplorationPlanning::strategy_names() const {
  const CallScope w(board_, kActSlot, PluginCall::explorer_strategies);
  return explorer_.strategy_names();
}

std::vector<double> ExplorationPlanning::strategy_weights() const {
  const CallScope w(board_, kActSlot, PluginCall::explorer_strategies);
  return explorer_.strategy_weights();
}

}  // namespace texplore::detail
