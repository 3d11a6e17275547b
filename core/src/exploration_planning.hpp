// Internal: what the architectures plan and act through, so that an
// explorer's targeted-exploration extensions (abi.h) work the same in the
// sequential architecture and in RTMBA. For a plain explorer it is one
// planner planning on the model and the explorer's choose. Beyond that:
//  * objectives (TX_EXPLORER_EXT_OBJECTIVES): one planner per objective,
//    each given a host-made explorer view whose planning reward is that
//    objective's; the explorer's act() chooses from every objective's values;
//  * a model view (TX_EXPLORER_EXT_MODEL_VIEW): every plan() call gets a
//    host-made model that answers from one member of the model, or from
//    every member as its own copy of the actions (the planners were created
//    for members x actions, and their values are merged by max over members,
//    book Eqs. 10-12);
//  * the observer (TX_EXPLORER_EXT_OBSERVER): every real experience;
//  * the prediction error (TX_EXPLORER_EXT_PREDICTION_ERROR): every real
//    experience with the model's error on it, before the model learns it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "call_board.hpp"
#include "texplore/abi.h"
#include "texplore/core/runner.hpp"
#include "texplore/sdk/handles.hpp"
#include "texplore/sdk/rng.hpp"
#include "texplore/sdk/spec.hpp"

namespace texplore::detail {

class ExplorationPlanning {
 public:
  // `agent` must outlive this; compose() has checked what the explorer needs.
  // Every plugin call is marked on `board` (may be null) for the watchdog.
  ExplorationPlanning(const Agent& agent, CallBoard* board);
  ~ExplorationPlanning();
  ExplorationPlanning(const ExplorationPlanning&) = delete;
  ExplorationPlanning& operator=(const ExplorationPlanning&) = delete;

  uint32_t objectives() const { return static_cast<uint32_t>(planners_.size()); }

  // [any] Plans every objective on `model` (or the explorer's view of it),
  // from the thread of board slot `slot`: each gets max_rollouts (0 = none),
  // and the time until `deadline_ns` (0 = none) is shared out evenly.
  // `budget_ns` is the time the watchdog allows beyond its timeout. Returns
  // the rollouts done.
  uint64_t plan(const tx_object* model, const std::vector<double>& s, const std::vector<uint32_t>& h,
                uint64_t max_rollouts, uint64_t deadline_ns, uint64_t now_ns, tx::Rng& rng, uint32_t slot,
                uint64_t budget_ns, uint8_t (*should_stop)(void*) = nullptr, void* stop_data = nullptr) const;
  // [any] UCT-RESET for every planner, from the thread of `slot`.
  void model_changed(uint32_t slot) const;
  // [act] The explorer's action from the planners' values at (s, h).
  uint32_t choose(const std::vector<double>& s, const std::vector<uint32_t>& h, tx::Rng& rng);
  // [act] A real experience, for an explorer that observes them and a
  // planner that learns from them (TX_PLANNER_EXT_OBSERVER). `model` is the
  // model before it learns `e`: an explorer that is told the model's
  // prediction error (TX_EXPLORER_EXT_PREDICTION_ERROR) gets it first.
  void observe(const tx::Experience& e, const tx_object* model) const;
  // [act] The env's seed experiences, before the first episode, for a
  // planner that learns from experiences (the book: Q-learning does a
  // Q-update on them), each as an episode of its own step; not to the
  // explorer, for which they are not experience.
  void learn_seeds(const std::vector<tx::Experience>& seeds) const;
  // [single] The explorer's episode_end; a member view may have changed.
  void episode_end(double episode_return) const;
  // The explorer's strategies and [act] their weights now
  // (TX_EXPLORER_EXT_STRATEGIES); empty for an explorer without them.
  std::vector<std::string> strategy_names() const;
  std::vector<double> strategy_weights() const;

  struct ObjectiveView;
  struct ModelView;

 private:
  const Agent& agent_;
  CallBoard* board_;
  tx::ExplorerRef explorer_;
  std::vector<tx::PlannerRef> planners_;
  // The planners that learn from real experience (TX_PLANNER_EXT_OBSERVER),
  // found once: observe() is on the act path of every step.
  std::vector<tx::PlannerRef> observing_;
  // Host-made explorers, one per objective (empty without objectives).
  std::vector<std::unique_ptr<ObjectiveView>> objective_views_;
  uint32_t view_kind_ = TX_MODEL_VIEW_AGGREGATE;
  uint32_t num_actions_ = 0, planning_actions_ = 0, members_ = 1;
  bool acts_ = false;  // chooses with the objectives' act()
  bool wants_errors_ = false;
  mutable std::vector<double> distribution_buf_;  // [act] only
  std::vector<double> raw_, values_;
};

}  // namespace texplore::detail
