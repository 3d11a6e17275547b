// Internal: Alg. A.1's model M as RTMBA shares it between the model thread,
// which replaces it, and the planning slices, which read it.
#pragma once

#include <memory>
#include <mutex>
#include <utility>

namespace texplore::detail {

template <class Model>
class SharedModel {
 public:
  explicit SharedModel(Model model) : current_(std::make_shared<const Model>(std::move(model))) {}

  // A slice keeps the model it got alive until it is done with it, even if
  // the model is replaced meanwhile.
  std::shared_ptr<const Model> get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return current_;
  }

  // Alg. A.1 lines 18-19 as one step: `next` becomes current first and only
  // then is the planner told (UCT-RESET). In the other order a slice that
  // starts between the two would rebuild confidence on the old model after
  // the reset, and nothing would lower it again.
  template <class Planner>
  void replace(std::shared_ptr<const Model> next, Planner& planner) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      current_ = std::move(next);
    }
    planner.model_changed();
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const Model> current_;
};

}  // namespace texplore::detail
