// Episode bookkeeping for episodic environments: the step count and the
// max_steps truncation, so every env reports `truncated` at exactly its cap
// and tells the host the cap it enforces (spec().max_steps). The SDK's env
// adapter already refuses steps before a reset and after an episode ended.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "texplore/sdk/error.hpp"
#include "texplore/sdk/spec.hpp"

namespace tx {

// Step counting for an episodic env with a cap: count() reports truncation
// when the cap is reached without a terminal state. A cap of 0 means none.
class EpisodeClock {
 public:
  explicit EpisodeClock(uint32_t cap = 0) : cap_(cap) {}
  // Begins an episode (call from reset).
  void start() { steps_ = 0, over_ = false; }
  // For envs driven outside the host's adapter (e.g. inside a wrapper).
  void check_can_step(const char* env) const {
    if (over_)
      throw StateError(std::string(env) + ": the episode is over; call reset before stepping");
  }
  // Counts one step; sets r.truncated when the cap is hit.
  void count(StepResult& r) {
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

// The part of an EnvSpec every capped episodic env fills the same way:
// episodic, and max_steps taken from the clock that enforces it, so what the
// host is told cannot drift from what the env does. An empty name is filled
// in with the plugin's name.
inline EnvSpec episodic_spec(const EpisodeClock& clock, std::string name = "") {
  EnvSpec s;
  s.name = std::move(name);
  s.episodic = true;
  s.max_steps = clock.cap();
  return s;
}

}  // namespace tx
