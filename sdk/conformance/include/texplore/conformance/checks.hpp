// texplore/conformance/checks.hpp -- the conformance suites without any test
// framework: one list of checks per plugin kind, each a function
// `void (Report&, const Subject&)`, and run_suite() to run a list.
//
//   #include "texplore/conformance/checks.hpp"
//   namespace tc = texplore::conformance;
//   tc::Subject s = tc::model_subject("my_model", "{}", "two_rooms", "{}", /*k=*/0);
//   for (const tc::CheckResult& r : tc::run_suite(TX_KIND_MODEL, s))
//     std::cout << (r.failed() ? "FAIL " : "PASS ") << r.name << "\n";
//
// It includes only the SDK and the host library's headers (runtime.hpp,
// param_tree.hpp): link TexploreSDK::conformance (which brings
// TexploreSDK::host). `texplore conform` runs these lists; the GoogleTest
// macros (texplore/conformance.hpp) turn each check into a TEST.
//
// What every kind's suite checks (the names are also the TEST names):
//  all       VtableWellFormed, UnknownExtensionIsNull, FeaturesMatchFunctions,
//            HasStableId (abi.hpp); UnknownParameterRefused,
//            BadParameterValuesRefused, Documented (parameters.hpp)
//  env       SpecSanity, ObservationsWithinBounds, SameSeedSameTrajectory,
//            CopyContinuesIdentically, CopyIsIndependent, ConcurrentCopies,
//            OutOfRangeActionRefused, SeedExperiencesWellFormed,
//            StepBeforeResetRefused, StepAfterEpisodeEndRefused
//  learner   UntrainedHasNoPrediction, LearnsConstant, LearnsSignal,
//            SameSeedSameSamples, CopyIsIndependent, ConcurrentQueries,
//            MemberIndexRefused
//  model     SensiblePredictions, StatsWellFormed, DistributionWellFormed,
//            SameSeedSameSamples, CopyIsIndependent, ConcurrentQueries,
//            OutOfRangeActionRefused, LongHistoryRefused, ShortHistoryAccepted
//  planner   ValuesFiniteAndBounded, SameSeedSameValues, CopyIsIndependent,
//            ConcurrentQueries, ConcurrentPlanning, ModelChangedKeepsWorking,
//            BadInputRefused
//  explorer  ChoosesValidActions, PrefersBetterActions, PlanningBonusWellFormed,
//            ExplorationExtensionsWellFormed, SameSeedSameChoices,
//            CopyIsIndependent, ConcurrentQueries
// docs/plugin-guide.md describes each.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "texplore/conformance/abi.hpp"
#include "texplore/conformance/common.hpp"
#include "texplore/conformance/env.hpp"
#include "texplore/conformance/explorer.hpp"
#include "texplore/conformance/learner.hpp"
#include "texplore/conformance/model.hpp"
#include "texplore/conformance/parameters.hpp"
#include "texplore/conformance/planner.hpp"
#include "texplore/conformance/report.hpp"
#include "texplore/conformance/run.hpp"

// The suites as X-macro lists, X(TestName, check_function, ...): the
// GoogleTest macros and the check lists below expand the same lists, so
// both always hold the same checks.
#define TEXPLORE_CONFORMANCE_ABI_CHECKS_(X, KIND, ...)                                         \
  X(VtableWellFormed, ::texplore::conformance::vtable_well_formed<KIND>, __VA_ARGS__)           \
  X(UnknownExtensionIsNull, ::texplore::conformance::unknown_extension_is_null<KIND>, __VA_ARGS__) \
  X(FeaturesMatchFunctions, ::texplore::conformance::features_match_functions<KIND>, __VA_ARGS__) \
  X(HasStableId, ::texplore::conformance::has_stable_id<KIND>, __VA_ARGS__)

#define TEXPLORE_CONFORMANCE_PARAMETER_CHECKS_(X, KIND, ...)                                           \
  X(UnknownParameterRefused, ::texplore::conformance::unknown_parameter_refused<KIND>, __VA_ARGS__)    \
  X(BadParameterValuesRefused, ::texplore::conformance::bad_parameter_values_refused<KIND>, __VA_ARGS__) \
  X(Documented, ::texplore::conformance::documented<KIND>, __VA_ARGS__)

#define TEXPLORE_ENV_CHECKS_(X, ...)                                                                  \
  TEXPLORE_CONFORMANCE_ABI_CHECKS_(X, TX_KIND_ENV, __VA_ARGS__)                                       \
  X(SpecSanity, ::texplore::conformance::env::spec_sanity, __VA_ARGS__)                               \
  X(ObservationsWithinBounds, ::texplore::conformance::env::observations_within_bounds, __VA_ARGS__)  \
  X(SameSeedSameTrajectory, ::texplore::conformance::env::same_seed_same_trajectory, __VA_ARGS__)     \
  X(CopyContinuesIdentically, ::texplore::conformance::env::copy_continues_identically, __VA_ARGS__)  \
  X(CopyIsIndependent, ::texplore::conformance::env::copy_is_independent, __VA_ARGS__)                \
  X(ConcurrentCopies, ::texplore::conformance::env::concurrent_copies, __VA_ARGS__)                   \
  X(OutOfRangeActionRefused, ::texplore::conformance::env::out_of_range_action_refused, __VA_ARGS__)  \
  X(SeedExperiencesWellFormed, ::texplore::conformance::env::seed_experiences_well_formed, __VA_ARGS__) \
  X(StepBeforeResetRefused, ::texplore::conformance::env::step_before_reset_refused, __VA_ARGS__)     \
  X(StepAfterEpisodeEndRefused, ::texplore::conformance::env::step_after_episode_end_refused, __VA_ARGS__) \
  X(TrueModelWellFormed, ::texplore::conformance::env::true_model_well_formed, __VA_ARGS__)          \
  TEXPLORE_CONFORMANCE_PARAMETER_CHECKS_(X, TX_KIND_ENV, __VA_ARGS__)

#define TEXPLORE_LEARNER_CHECKS_(X, ...)                                                                 \
  TEXPLORE_CONFORMANCE_ABI_CHECKS_(X, TX_KIND_LEARNER, __VA_ARGS__)                                      \
  X(UntrainedHasNoPrediction, ::texplore::conformance::learner::untrained_has_no_prediction, __VA_ARGS__) \
  X(LearnsConstant, ::texplore::conformance::learner::learns_constant, __VA_ARGS__)                      \
  X(LearnsSignal, ::texplore::conformance::learner::learns_signal, __VA_ARGS__)                          \
  X(SameSeedSameSamples, ::texplore::conformance::learner::same_seed_same_samples, __VA_ARGS__)          \
  X(CopyIsIndependent, ::texplore::conformance::learner::copy_is_independent, __VA_ARGS__)               \
  X(ConcurrentQueries, ::texplore::conformance::learner::concurrent_queries, __VA_ARGS__)                \
  X(MemberIndexRefused, ::texplore::conformance::learner::member_index_refused, __VA_ARGS__)             \
  TEXPLORE_CONFORMANCE_PARAMETER_CHECKS_(X, TX_KIND_LEARNER, __VA_ARGS__)

#define TEXPLORE_MODEL_CHECKS_(X, ...)                                                                 \
  TEXPLORE_CONFORMANCE_ABI_CHECKS_(X, TX_KIND_MODEL, __VA_ARGS__)                                      \
  X(SensiblePredictions, ::texplore::conformance::model::sensible_predictions, __VA_ARGS__)            \
  X(StatsWellFormed, ::texplore::conformance::model::stats_well_formed, __VA_ARGS__)                   \
  X(DistributionWellFormed, ::texplore::conformance::model::distribution_well_formed, __VA_ARGS__)     \
  X(SameSeedSameSamples, ::texplore::conformance::model::same_seed_same_samples, __VA_ARGS__)          \
  X(CopyIsIndependent, ::texplore::conformance::model::copy_is_independent, __VA_ARGS__)               \
  X(ConcurrentQueries, ::texplore::conformance::model::concurrent_queries, __VA_ARGS__)                \
  X(OutOfRangeActionRefused, ::texplore::conformance::model::out_of_range_action_refused, __VA_ARGS__) \
  X(LongHistoryRefused, ::texplore::conformance::model::long_history_refused, __VA_ARGS__)             \
  X(ShortHistoryAccepted, ::texplore::conformance::model::short_history_accepted, __VA_ARGS__)         \
  TEXPLORE_CONFORMANCE_PARAMETER_CHECKS_(X, TX_KIND_MODEL, __VA_ARGS__)

#define TEXPLORE_PLANNER_CHECKS_(X, ...)                                                                  \
  TEXPLORE_CONFORMANCE_ABI_CHECKS_(X, TX_KIND_PLANNER, __VA_ARGS__)                                       \
  X(ValuesFiniteAndBounded, ::texplore::conformance::planner::values_finite_and_bounded, __VA_ARGS__)     \
  X(SameSeedSameValues, ::texplore::conformance::planner::same_seed_same_values, __VA_ARGS__)             \
  X(CopyIsIndependent, ::texplore::conformance::planner::copy_is_independent, __VA_ARGS__)                \
  X(ConcurrentQueries, ::texplore::conformance::planner::concurrent_queries, __VA_ARGS__)                 \
  X(ConcurrentPlanning, ::texplore::conformance::planner::concurrent_planning, __VA_ARGS__)               \
  X(ModelChangedKeepsWorking, ::texplore::conformance::planner::model_changed_keeps_working, __VA_ARGS__) \
  X(BadInputRefused, ::texplore::conformance::planner::bad_input_refused, __VA_ARGS__)                    \
  TEXPLORE_CONFORMANCE_PARAMETER_CHECKS_(X, TX_KIND_PLANNER, __VA_ARGS__)

#define TEXPLORE_EXPLORER_CHECKS_(X, ...)                                                                  \
  TEXPLORE_CONFORMANCE_ABI_CHECKS_(X, TX_KIND_EXPLORER, __VA_ARGS__)                                       \
  X(ChoosesValidActions, ::texplore::conformance::explorer::chooses_valid_actions, __VA_ARGS__)            \
  X(PrefersBetterActions, ::texplore::conformance::explorer::prefers_better_actions, __VA_ARGS__)          \
  X(PlanningBonusWellFormed, ::texplore::conformance::explorer::planning_bonus_well_formed, __VA_ARGS__)   \
  X(ExplorationExtensionsWellFormed, ::texplore::conformance::explorer::exploration_extensions_well_formed,   \
    __VA_ARGS__)                                                                                           \
  X(SameSeedSameChoices, ::texplore::conformance::explorer::same_seed_same_choices, __VA_ARGS__)           \
  X(CopyIsIndependent, ::texplore::conformance::explorer::copy_is_independent, __VA_ARGS__)                \
  X(ConcurrentQueries, ::texplore::conformance::explorer::concurrent_queries, __VA_ARGS__)                 \
  TEXPLORE_CONFORMANCE_PARAMETER_CHECKS_(X, TX_KIND_EXPLORER, __VA_ARGS__)

#define TEXPLORE_CONFORMANCE_LIST_ENTRY_(TEST_NAME, FN, ...) ::texplore::conformance::Check{#TEST_NAME, &FN},

namespace texplore {
namespace conformance {

// The checks of `kind`'s suite, in the order `texplore conform` runs them.
inline const std::vector<Check>& suite(tx_kind kind) {
  static const std::vector<Check> env{TEXPLORE_ENV_CHECKS_(TEXPLORE_CONFORMANCE_LIST_ENTRY_, _)};
  static const std::vector<Check> learner{TEXPLORE_LEARNER_CHECKS_(TEXPLORE_CONFORMANCE_LIST_ENTRY_, _)};
  static const std::vector<Check> model{TEXPLORE_MODEL_CHECKS_(TEXPLORE_CONFORMANCE_LIST_ENTRY_, _)};
  static const std::vector<Check> planner{TEXPLORE_PLANNER_CHECKS_(TEXPLORE_CONFORMANCE_LIST_ENTRY_, _)};
  static const std::vector<Check> explorer{TEXPLORE_EXPLORER_CHECKS_(TEXPLORE_CONFORMANCE_LIST_ENTRY_, _)};
  switch (kind) {
    case TX_KIND_ENV: return env;
    case TX_KIND_LEARNER: return learner;
    case TX_KIND_MODEL: return model;
    case TX_KIND_PLANNER: return planner;
    case TX_KIND_EXPLORER: return explorer;
  }
  static const std::vector<Check> none;
  return none;
}

// Runs every check of `kind`'s suite on `subject`, one after the other;
// `on_result` (may be empty) sees each result as soon as it is known.
template <class OnResult>
std::vector<CheckResult> run_suite(tx_kind kind, const Subject& subject, OnResult on_result) {
  std::vector<CheckResult> results;
  for (const Check& check : suite(kind)) {
    results.push_back(run_check(check, subject));
    on_result(results.back());
  }
  return results;
}

inline std::vector<CheckResult> run_suite(tx_kind kind, const Subject& subject) {
  return run_suite(kind, subject, [](const CheckResult&) {});
}

// Subjects as the GoogleTest macros take them.
inline Subject env_subject(std::string name, ParamText params) {
  Subject s;
  s.name = std::move(name);
  s.params = std::move(params);
  return s;
}

inline Subject learner_subject(std::string name, ParamText params, uint32_t num_inputs) {
  Subject s = env_subject(std::move(name), std::move(params));
  s.num_inputs = num_inputs;
  return s;
}

inline Subject explorer_subject(std::string name, ParamText params, std::string env, ParamText env_params) {
  Subject s = env_subject(std::move(name), std::move(params));
  s.env = std::move(env);
  s.env_params = std::move(env_params);
  return s;
}

inline Subject model_subject(std::string name, ParamText params, std::string env, ParamText env_params,
                             uint32_t history_length) {
  Subject s = explorer_subject(std::move(name), std::move(params), std::move(env), std::move(env_params));
  s.history_length = history_length;
  return s;
}

inline Subject planner_subject(std::string name, ParamText params, std::string model, ParamText model_params,
                               std::string env, ParamText env_params) {
  Subject s = explorer_subject(std::move(name), std::move(params), std::move(env), std::move(env_params));
  s.model = std::move(model);
  s.model_params = std::move(model_params);
  return s;
}

}  // namespace conformance
}  // namespace texplore
