/* Shared by abi_c99.c (C99) and test_abi_layout.cpp (C++17): the list of
 * ABI struct fields whose offsets and struct sizes must agree between a C and
 * a C++ compiler. */
#ifndef TEXPLORE_TEST_ABI_LAYOUT_H
#define TEXPLORE_TEST_ABI_LAYOUT_H

#include <stddef.h>

#include "texplore/abi.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tx_layout_entry {
  const char* name;
  unsigned long offset;
  unsigned long size; /* of the whole struct */
} tx_layout_entry;

size_t tx_abi_c_layout(const tx_layout_entry** out);
int tx_abi_c_smoke(void);
/* The same table (1.0 fields only), compiled against the frozen 1.0 header
 * (abi10_layout.c); also the sizes the 1.0 enums had. */
size_t tx_abi10_layout(const tx_layout_entry** out);
size_t tx_abi10_enum_size(void);

#ifdef __cplusplus
}
#endif

/* X-macro: X(type, field) for every field of every ABI 1.0 struct. Frozen
 * like the 1.0 header: abi10_layout.c compiles it against that header. */
#define TX_ABI10_LAYOUT_FIELDS(X)                                                           \
  X(tx_error, text)                                                                         \
  X(tx_rng, s)                                                                              \
  X(tx_params_api, struct_size) X(tx_params_api, type) X(tx_params_api, scalar)             \
  X(tx_params_api, size) X(tx_params_api, at) X(tx_params_api, key_at)                      \
  X(tx_params_api, get) X(tx_params_api, location) X(tx_params_api, path)                   \
  X(tx_params_api, key_location)                                                            \
  X(tx_param_spec, struct_size) X(tx_param_spec, name) X(tx_param_spec, type)               \
  X(tx_param_spec, default_value) X(tx_param_spec, description) X(tx_param_spec, has_min)   \
  X(tx_param_spec, has_max) X(tx_param_spec, min) X(tx_param_spec, max)                     \
  X(tx_param_spec, choices)                                                                 \
  X(tx_feature_spec, struct_size) X(tx_feature_spec, name) X(tx_feature_spec, min)          \
  X(tx_feature_spec, max) X(tx_feature_spec, is_integer)                                    \
  X(tx_env_spec, struct_size) X(tx_env_spec, name) X(tx_env_spec, num_features)             \
  X(tx_env_spec, features) X(tx_env_spec, feature_stride) X(tx_env_spec, num_actions)       \
  X(tx_env_spec, action_names) X(tx_env_spec, reward_min) X(tx_env_spec, reward_max)        \
  X(tx_env_spec, discount) X(tx_env_spec, episodic) X(tx_env_spec, max_steps)               \
  X(tx_env_spec, action_rate_hz) X(tx_env_spec, has_realtime)                               \
  X(tx_experience, struct_size) X(tx_experience, state) X(tx_experience, history)           \
  X(tx_experience, history_length) X(tx_experience, action) X(tx_experience, next_state)    \
  X(tx_experience, reward) X(tx_experience, terminal)                                       \
  X(tx_outcome, value) X(tx_outcome, probability)                                           \
  X(tx_step_result, struct_size) X(tx_step_result, reward) X(tx_step_result, terminated)    \
  X(tx_step_result, truncated)                                                              \
  X(tx_model_stats, struct_size) X(tx_model_stats, members) X(tx_model_stats, variance)     \
  X(tx_model_stats, disagreement) X(tx_model_stats, novelty) X(tx_model_stats, visits)      \
  X(tx_model_sample, struct_size) X(tx_model_sample, reward) X(tx_model_sample, terminal)   \
  X(tx_object, struct_size) X(tx_object, kind) X(tx_object, vtable) X(tx_object, instance)  \
  X(tx_object, host_ref)                                                                    \
  X(tx_create_args, struct_size) X(tx_create_args, host) X(tx_create_args, params)          \
  X(tx_create_args, seed) X(tx_create_args, instance_name) X(tx_create_args, env)           \
  X(tx_create_args, history_length) X(tx_create_args, num_inputs) X(tx_create_args, inputs) \
  X(tx_create_args, input_stride) X(tx_create_args, overrides)                              \
  X(tx_create_args, num_overrides)                                                          \
  X(tx_host, struct_size) X(tx_host, abi_major) X(tx_host, abi_minor) X(tx_host, host_data) \
  X(tx_host, params) X(tx_host, log) X(tx_host, now_ns) X(tx_host, rng_init)                \
  X(tx_host, create_object) X(tx_host, copy_object) X(tx_host, destroy_object)              \
  X(tx_env_vtable, struct_size) X(tx_env_vtable, destroy) X(tx_env_vtable, copy)            \
  X(tx_env_vtable, spec) X(tx_env_vtable, reset) X(tx_env_vtable, step)                     \
  X(tx_env_vtable, seed_experiences) X(tx_env_vtable, realtime_start)                       \
  X(tx_env_vtable, realtime_submit) X(tx_env_vtable, realtime_wait)                         \
  X(tx_env_vtable, realtime_stop)                                                           \
  X(tx_learner_vtable, struct_size) X(tx_learner_vtable, destroy) X(tx_learner_vtable, copy) \
  X(tx_learner_vtable, update) X(tx_learner_vtable, predict) X(tx_learner_vtable, sample)   \
  X(tx_learner_vtable, num_members) X(tx_learner_vtable, predict_member)                    \
  X(tx_model_vtable, struct_size) X(tx_model_vtable, destroy) X(tx_model_vtable, copy)      \
  X(tx_model_vtable, update) X(tx_model_vtable, sample) X(tx_model_vtable, stats)           \
  X(tx_model_vtable, distribution)                                                          \
  X(tx_plan_budget, struct_size) X(tx_plan_budget, max_rollouts)                            \
  X(tx_plan_budget, deadline_ns)                                                            \
  X(tx_planner_vtable, struct_size) X(tx_planner_vtable, destroy) X(tx_planner_vtable, copy) \
  X(tx_planner_vtable, plan) X(tx_planner_vtable, action_values)                            \
  X(tx_planner_vtable, model_changed)                                                       \
  X(tx_explorer_vtable, struct_size) X(tx_explorer_vtable, destroy)                         \
  X(tx_explorer_vtable, copy) X(tx_explorer_vtable, choose)                                 \
  X(tx_explorer_vtable, planning_bonus) X(tx_explorer_vtable, episode_end)                  \
  X(tx_factory, struct_size) X(tx_factory, kind) X(tx_factory, name) X(tx_factory, version) \
  X(tx_factory, description) X(tx_factory, num_params) X(tx_factory, params)                \
  X(tx_factory, param_stride) X(tx_factory, vtable) X(tx_factory, create)                   \
  X(tx_library, struct_size) X(tx_library, abi_major) X(tx_library, abi_minor)              \
  X(tx_library, library_name) X(tx_library, num_factories) X(tx_library, factories)         \
  X(tx_library, factory_stride)

/* The fields ABI 1.1 appended, and its new structs. */
#define TX_ABI11_ADDED_FIELDS(X)                                                            \
  X(tx_host, get_extension)                                                                 \
  X(tx_host_plugins_ext, struct_size) X(tx_host_plugins_ext, find)                          \
  X(tx_host_loader_ext, struct_size) X(tx_host_loader_ext, load_file)                       \
  X(tx_object_header, struct_size) X(tx_object_header, destroy) X(tx_object_header, copy)   \
  X(tx_env_vtable, get_extension) X(tx_learner_vtable, get_extension)                       \
  X(tx_model_vtable, get_extension) X(tx_plan_budget, should_stop)                          \
  X(tx_plan_budget, stop_data) X(tx_planner_vtable, get_extension)                          \
  X(tx_explorer_vtable, get_extension) X(tx_factory, id) X(tx_factory, num_features)        \
  X(tx_factory, features)

/* The structs ABI 1.2 added (targeted exploration). */
#define TX_ABI12_ADDED_FIELDS(X)                                                            \
  X(tx_model_stats_ext, struct_size) X(tx_model_stats_ext, provided)                        \
  X(tx_model_members_ext, struct_size) X(tx_model_members_ext, num_members)                 \
  X(tx_model_members_ext, sample_member)                                                    \
  X(tx_planning_step, struct_size) X(tx_planning_step, state) X(tx_planning_step, history)  \
  X(tx_planning_step, history_length) X(tx_planning_step, action)                           \
  X(tx_planning_step, next_state) X(tx_planning_step, reward) X(tx_planning_step, terminal) \
  X(tx_planning_step, stats)                                                                \
  X(tx_planning_reward, struct_size) X(tx_planning_reward, task_weight)                     \
  X(tx_planning_reward, intrinsic) X(tx_planning_reward, ends)                              \
  X(tx_explorer_planning_reward_ext, struct_size)                                           \
  X(tx_explorer_planning_reward_ext, stats_needed) X(tx_explorer_planning_reward_ext, reward) \
  X(tx_explorer_objectives_ext, struct_size) X(tx_explorer_objectives_ext, num_objectives)  \
  X(tx_explorer_objectives_ext, stats_needed) X(tx_explorer_objectives_ext, reward)         \
  X(tx_explorer_objectives_ext, act)                                                        \
  X(tx_explorer_observer_ext, struct_size) X(tx_explorer_observer_ext, observe)             \
  X(tx_explorer_model_view_ext, struct_size) X(tx_explorer_model_view_ext, kind)            \
  X(tx_explorer_model_view_ext, member)                                                     \
  X(tx_explorer_strategies_ext, struct_size) X(tx_explorer_strategies_ext, num_strategies)  \
  X(tx_explorer_strategies_ext, strategy_name) X(tx_explorer_strategies_ext, weight)        \
  X(tx_explorer_strategies_ext, current)

// 1.3: the planner observer extension.
#define TX_ABI13_ADDED_FIELDS(X)                                                            \
  X(tx_planner_observer_ext, struct_size) X(tx_planner_observer_ext, observe)               \
  X(tx_planner_observer_ext, episode_end)

#define TX_ABI_LAYOUT_FIELDS(X) \
  TX_ABI10_LAYOUT_FIELDS(X) TX_ABI11_ADDED_FIELDS(X) TX_ABI12_ADDED_FIELDS(X) TX_ABI13_ADDED_FIELDS(X)

#endif
