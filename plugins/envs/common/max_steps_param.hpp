// The `max_steps` parameter of the episodic env plugins: the cap their
// EpisodeClock enforces. Name, type and range are a convention every env
// follows, so they are written once here; the default and the description
// stay each env's own (they are user docs shown by `texplore describe`).
// Header-only, SDK headers only; not a plugin.
#pragma once

#include <cstdint>

#include "texplore/sdk.hpp"

namespace txenv {

// Schema entry: integer `max_steps`, 0 (= no cap) to 1e8 steps.
inline tx::ParamDef max_steps_param(const char* default_steps, const char* description) {
  return tx::param::integer("max_steps", default_steps, description).range(0, 100000000);
}

// The validated value, as an EpisodeClock cap.
inline uint32_t read_max_steps(const tx::Params& p) {
  return static_cast<uint32_t>(p.get_int("max_steps"));
}

}  // namespace txenv
