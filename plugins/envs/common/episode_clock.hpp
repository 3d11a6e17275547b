// Episode bookkeeping shared by the episodic env plugins: the step count, the
// max_steps truncation and the refusal to step a finished episode. Every env
// did this by hand with the same counters and the same message; one class
// keeps the rule (and the error text users see) identical everywhere.
// Header-only, SDK headers only; not a plugin.
#pragma once

#include <cstdint>
#include <string>

#include "texplore/sdk.hpp"

namespace txenv {

// Step counting for an episodic env with a cap: count() reports truncation
// when the cap is reached without a terminal state, and check_can_step()
// refuses steps after an episode ended (the caller must reset). A cap of 0
// means no cap.
class EpisodeClock {
 public:
  explicit EpisodeClock(uint32_t cap = 0) : cap_(cap) {}
  // Begins an episode (call from reset).
  void start() { steps_ = 0, over_ = false; }
  void check_can_step(const char* env) const {
    if (over_)
      throw tx::StateError(std::string(env) + ": the episode is over; call reset before stepping");
  }
  // Counts one step; sets r.truncated when the cap is hit.
  void count(tx::StepResult& r) {
    ++steps_;
    if (!r.terminated && cap_ > 0 && steps_ >= cap_) r.truncated = true;
    over_ = r.terminated || r.truncated;
  }
  uint32_t steps() const { return steps_; }
  uint32_t cap() const { return cap_; }
  // True once the episode has terminated or been truncated, until start().
  bool over() const { return over_; }

 private:
  uint32_t cap_ = 0, steps_ = 0;
  bool over_ = false;
};

}  // namespace txenv
