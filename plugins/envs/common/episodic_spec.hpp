// The part of an EnvSpec that every capped episodic env fills the same way:
// its name, episodic = true and max_steps taken from the EpisodeClock that
// enforces the cap, so that what the host is told cannot drift from what the
// env does. Features, actions, rewards, discount and rate stay each env's own.
// Header-only, SDK headers only; not a plugin.
#pragma once

#include <string>
#include <utility>

#include "episode_clock.hpp"
#include "texplore/sdk.hpp"

namespace txenv {

inline tx::EnvSpec episodic_spec(std::string name, const EpisodeClock& clock) {
  tx::EnvSpec s;
  s.name = std::move(name);
  s.episodic = true;
  s.max_steps = clock.cap();
  return s;
}

}  // namespace txenv
