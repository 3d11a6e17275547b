// texplore/sdk.hpp -- the header-only C++ SDK for texplore plugins.
//
// Write a class deriving from tx::Env, tx::Learner, tx::Model, tx::Planner or
// tx::Explorer with a constructor taking `const tx::Context&` and a
// `static tx::Info info()`, then export it with TEXPLORE_EXPORT_PLUGINS(Class).
// See docs/plugin-guide.md.
#pragma once

#include "texplore/abi.h"
#include "texplore/sdk/discretize.hpp"
#include "texplore/sdk/env_params.hpp"
#include "texplore/sdk/episode_clock.hpp"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/handles.hpp"
#include "texplore/sdk/params.hpp"
#include "texplore/sdk/plugin.hpp"
#include "texplore/sdk/plugin_choice.hpp"
#include "texplore/sdk/rng.hpp"
#include "texplore/sdk/spec.hpp"
