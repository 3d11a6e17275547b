// texplore/conformance.hpp -- the GoogleTest conformance suites, one per
// plugin kind, that every plugin (in-tree or third-party) is expected to pass.
//
//   #include "texplore/conformance.hpp"
//   TEXPLORE_ENV_CONFORMANCE(Suite, "env_name", "yaml params");
//   TEXPLORE_LEARNER_CONFORMANCE(Suite, "learner_name", "yaml params", num_inputs);
//   TEXPLORE_MODEL_CONFORMANCE(Suite, "model_name", "yaml params",
//                              "env_name", "env yaml params", history_length);
//   TEXPLORE_PLANNER_CONFORMANCE(Suite, "planner_name", "yaml params",
//                                "model_name", "model yaml params",
//                                "env_name", "env yaml params");
//   TEXPLORE_EXPLORER_CONFORMANCE(Suite, "explorer_name", "yaml params",
//                                 "env_name", "env yaml params");
//
// Each macro defines a set of TESTs in test suite `Suite`: spec sanity,
// seeding reproducibility, copy independence, thread safety of the [const]
// and [any] queries (run the test under TSan to make this check bite), and
// refusal of bad parameters and out-of-range arguments. Plugins are loaded
// through the real ABI by texplore::Runtime; see conformance/common.hpp for
// where it looks (TEXPLORE_PLUGIN_PATH) and docs/plugin-guide.md for the
// exact list of checks.
//
// Link the test with TexploreSDK::conformance and GTest::gtest_main.
#pragma once

#include "texplore/conformance/common.hpp"
#include "texplore/conformance/env.hpp"
#include "texplore/conformance/explorer.hpp"
#include "texplore/conformance/learner.hpp"
#include "texplore/conformance/model.hpp"
#include "texplore/conformance/planner.hpp"
