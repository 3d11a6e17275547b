// texplore/conformance.hpp -- the conformance suites as GoogleTest TESTs, one
// suite per plugin kind, that every plugin (in-tree or third-party) is
// expected to pass.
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
// Each macro defines one TEST per check of the kind's suite in test suite
// `Suite`: the ABI's demands on the vtable, the factory's features and id;
// spec sanity, seeding reproducibility, copy independence, thread safety of
// the [const] and [any] queries (run the test under TSan to make this check
// bite), and refusal of bad parameters and out-of-range arguments. Plugins
// are loaded through the real ABI by texplore::Runtime; see
// conformance/common.hpp for where it looks (TEXPLORE_PLUGIN_PATH),
// conformance/checks.hpp for the list of checks and docs/plugin-guide.md for
// what each checks.
//
// Link the test with TexploreSDK::conformance and GTest::gtest_main. The
// same checks run without GoogleTest through texplore/conformance/checks.hpp
// and `texplore conform`.
#pragma once

#include "texplore/conformance/checks.hpp"
#include "texplore/conformance/gtest.hpp"
