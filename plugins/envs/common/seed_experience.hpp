// Seed experiences made the way the original code makes them: from a given
// state, through the env's own transition (with its noise), the random draws
// coming from a dedicated stream of the object's seed so that they never
// disturb the episode stream and repeat on every call. Several env plugins
// built these by hand with the same fields in the same order.
// Header-only, SDK headers only; not a plugin.
#pragma once

#include <cstdint>

#include "texplore/sdk.hpp"

namespace txenv {

// The stream of the object's seed reserved for seed experiences.
constexpr uint64_t kSeedStream = 0x5eed;
inline tx::Rng seed_rng(uint64_t object_seed) { return tx::Rng(object_seed, kSeedStream); }

// One seed experience: observe(s) before and after transition(s), which
// advances the state `s` in place (taking `action`, as the caller bound it)
// and returns the step's reward and termination.
template <class State, class Observe, class Transition>
tx::Experience experience_through(State s, uint32_t action, Observe observe, Transition transition) {
  tx::Experience e;
  e.state = observe(static_cast<const State&>(s));
  e.action = action;
  const tx::StepResult r = transition(s);
  e.next_state = observe(static_cast<const State&>(s));
  e.reward = r.reward;
  e.terminal = r.terminated;
  return e;
}

}  // namespace txenv
