/*
 * texplore/abi.h -- the stable C ABI between the texplore host and its plugins.
 *
 * Rules (see docs/architecture.md and docs/plugin-guide.md):
 *  - A plugin library exports exactly one symbol, TX_ENTRY_SYMBOL, of type
 *    tx_entry_fn. Nothing else in the library may run before it, so keep
 *    static initialisation trivial (function-local statics only).
 *  - Versioning is major.minor. A different major is refused by both sides.
 *    Within a major, structs only grow: every struct that may grow starts with
 *    `struct_size`, fields and function pointers are only appended, and a
 *    reader never touches a field that lies beyond the size the writer set.
 *  - Arrays of growable structs travel with an explicit element stride.
 *  - Only C types cross. Memory is freed by the side that allocated it.
 *    Pointers returned by a plugin stay valid for the lifetime of the object
 *    that returned them unless the function says otherwise.
 *  - Every fallible call returns tx_status and, on failure, writes a
 *    NUL-terminated message into the caller's tx_error.
 *  - Thread safety is stated per function:
 *      [any]    callable from many threads at once on one instance;
 *      [const]  callable concurrently with other [const] and [any] calls on
 *               the same instance, never concurrently with a mutating call;
 *      [single] the caller serialises all calls on this instance.
 *
 *  - Optional functions are NULL when absent (a NULL pointer, not a stub that
 *    fails): a reader tests the pointer (and the size) before calling. The
 *    host refuses, at load, a vtable shorter than its kind needs at ABI 1.0
 *    or one whose required function is NULL, naming the missing function.
 *  - Kinds and extension ids only grow. A host skips, with a warning naming
 *    the file, a factory of a kind it does not know; a get_extension call
 *    with an id the callee does not know returns NULL. Neither refuses a
 *    library, so new kinds and extensions need no major bump.
 *
 * History: 1.0 first release. 1.1 (additive): tx_object_header names the
 * prefix every vtable shares; every vtable and tx_host gained get_extension;
 * factories gained a stable reverse-DNS `id` and a `features` list; enum
 * typed struct fields became uint32_t (same size and alignment);
 * tx_plan_budget gained a stop condition; host extensions TX_HOST_EXT_*.
 * 1.2 (additive): the targeted-exploration extensions at the end of this
 * header (model statistics and members, explorer planning rewards with their
 * `ends` flag, objectives, observer, model views and strategies; the [act]
 * tag) and TX_FEATURE_PLANNER_PLANNING_REWARD. A 1.1 host never asks for
 * them and a 1.1 plugin never offers them, so either loads with the other.
 * 1.3 (additive): the planner extension TX_PLANNER_EXT_OBSERVER, through
 * which a model-free learner (Q-learning, SARSA, Dyna's direct update) sees
 * the real experience; a 1.2 host never offers it experiences, and a 1.2
 * planner never offers the extension.
 * 1.4 (additive): the env extension TX_ENV_EXT_TRUE_MODEL (the domain's own
 * transition distribution at states it draws) and the model extension
 * TX_MODEL_EXT_PROBABILITY (the probability a model gives to one next
 * state), with which a host measures a learned model against the domain
 * (the book's Fig. 6.8); a 1.3 host never asks for them.
 * 1.5 (additive): the explorer extension TX_EXPLORER_EXT_PREDICTION_ERROR
 * (the model's error on each real experience, before it learns from it,
 * for explorers rewarding competence progress or prediction error, the
 * book's Sec. 6.2.2 comparisons); a 1.4 host never offers it errors.
 * test/abi keeps a frozen copy of the 1.0 header and loads binaries built
 * from it.
 *
 * This header is C99 and C++17 clean; a test compiles it as both.
 */
#ifndef TEXPLORE_ABI_H
#define TEXPLORE_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TX_ABI_MAJOR 1
#define TX_ABI_MINOR 5
#define TX_ENTRY_SYMBOL "texplore_plugin_entry"
#define TX_ERROR_CAPACITY 1024

#if defined(_WIN32)
#define TX_EXPORT __declspec(dllexport)
#else
#define TX_EXPORT __attribute__((visibility("default")))
#endif

/* ------------------------------------------------------------------ */
/* Status and errors                                                   */
/* ------------------------------------------------------------------ */

typedef enum tx_status {
  TX_OK = 0,
  TX_ERR_INVALID_ARGUMENT = 1, /* e.g. an action index out of range       */
  TX_ERR_PARAMETER = 2,        /* a parameter refused; message names key  */
  TX_ERR_STATE = 3,            /* call not valid in the object's state    */
  TX_ERR_BUFFER_TOO_SMALL = 4, /* required size reported, nothing written */
  TX_ERR_UNSUPPORTED = 5,      /* optional capability not offered         */
  TX_ERR_ABI = 6,              /* version or struct-size mismatch         */
  TX_ERR_NOT_FOUND = 7,        /* e.g. no plugin of that name             */
  TX_ERR_INTERNAL = 8          /* a bug or an exception inside the plugin */
} tx_status;

/* Caller-owned buffer for one error message. The callee writes a
 * NUL-terminated string of at most TX_ERROR_CAPACITY-1 bytes. */
typedef struct tx_error {
  char text[TX_ERROR_CAPACITY];
} tx_error;

/* ------------------------------------------------------------------ */
/* Plugin kinds                                                        */
/* ------------------------------------------------------------------ */

/* Structs hold a kind as uint32_t (1.1; the same size as the 1.0 enum).
 * Later minor versions may add kinds; a host skips factories of kinds it
 * does not know. */
typedef enum tx_kind {
  TX_KIND_ENV = 1,      /* an environment (the book's domains)            */
  TX_KIND_LEARNER = 2,  /* a supervised learner (tree, forest, table)     */
  TX_KIND_MODEL = 3,    /* an MDP model built from experiences            */
  TX_KIND_PLANNER = 4,  /* computes action values on a model              */
  TX_KIND_EXPLORER = 5  /* shapes planning and picks the action           */
} tx_kind;

/* ------------------------------------------------------------------ */
/* Extensions and features (1.1)                                       */
/* ------------------------------------------------------------------ */

/* Extension and feature ids are stable reverse-DNS strings. Ids beginning
 * with "org.texplore." are defined by this header; anyone else uses a
 * domain of their own ("com.example.my_capability"). An incompatible change
 * of an extension gets a new id; a compatible one grows its struct (every
 * extension struct starts with struct_size).
 *
 * get_extension(self, id) [any]: the extension `id` of an object (or, for
 * tx_host, of the host), or NULL when it does not offer it. The returned
 * pointer stays valid as long as the object (host) lives. */
typedef const void* (*tx_get_extension_fn)(const void* self, const char* id);

/* Features a factory declares in tx_factory.features: what the plugin offers
 * beyond its kind's required functions, so a host or another plugin can
 * check before creating it. The SDK fills these from what a class overrides. */
#define TX_FEATURE_ENV_REALTIME "org.texplore.env.realtime"
#define TX_FEATURE_LEARNER_ENSEMBLE "org.texplore.learner.ensemble"
/* Accepts the parameter `feature_drop` (probability of ignoring each input
 * feature at a split), which random_forest passes to its members. */
#define TX_FEATURE_LEARNER_FEATURE_DROP "org.texplore.learner.feature_drop"
#define TX_FEATURE_MODEL_DISTRIBUTION "org.texplore.model.distribution"
#define TX_FEATURE_EXPLORER_PLANNING_BONUS "org.texplore.explorer.planning_bonus"
#define TX_FEATURE_EXPLORER_EPISODE_END "org.texplore.explorer.episode_end"
/* The planner applies an explorer's TX_EXPLORER_EXT_PLANNING_REWARD (and
 * so the rewards of the host's per-objective explorer views) to every
 * simulated step. A host refuses to plan an explorer that shapes rewards
 * that way with a planner that does not declare it. */
#define TX_FEATURE_PLANNER_PLANNING_REWARD "org.texplore.planner.planning_reward"

/* ------------------------------------------------------------------ */
/* Random streams                                                      */
/* ------------------------------------------------------------------ */

/* State of a xoshiro256** generator. Frozen layout (never grows). The SDK and
 * the host both implement the same generator over it, so a stream seeded by
 * the host continues identically inside a plugin. Caller-owned: a function
 * that takes a tx_rng* advances it and is otherwise stateless w.r.t. it,
 * which is what makes concurrent [const] queries reproducible. */
typedef struct tx_rng {
  uint64_t s[4];
} tx_rng;

/* ------------------------------------------------------------------ */
/* Parameters: a read-only view of the plugin's YAML node              */
/* ------------------------------------------------------------------ */

typedef struct tx_param_node tx_param_node; /* opaque, owned by the host */

typedef enum tx_node_type {
  TX_NODE_NULL = 0,
  TX_NODE_SCALAR = 1,
  TX_NODE_LIST = 2,
  TX_NODE_MAP = 3
} tx_node_type;

/* All functions are [any]; nodes live as long as the object they were given
 * to (the host keeps them alive), so a plugin may keep node pointers. */
typedef struct tx_params_api {
  uint32_t struct_size;
  tx_node_type (*type)(const tx_param_node* node);
  /* Text of a scalar ("" for non-scalars). */
  const char* (*scalar)(const tx_param_node* node);
  /* Number of elements of a list or entries of a map; 0 otherwise. */
  size_t (*size)(const tx_param_node* node);
  /* i-th list element or i-th map value; NULL when out of range. */
  const tx_param_node* (*at)(const tx_param_node* node, size_t index);
  /* i-th map key; NULL when not a map or out of range. */
  const char* (*key_at)(const tx_param_node* node, size_t index);
  /* Map lookup; NULL when absent or not a map. */
  const tx_param_node* (*get)(const tx_param_node* node, const char* key);
  /* "file.yaml:LINE:COL" of the node, for error messages. */
  const char* (*location)(const tx_param_node* node);
  /* Dotted path from the document root, e.g. "agent.model.params.trees". */
  const char* (*path)(const tx_param_node* node);
  /* "file.yaml:LINE:COL" of the i-th map key (where an unknown key is). */
  const char* (*key_location)(const tx_param_node* node, size_t index);
} tx_params_api;

/* Parameter schema, used by the host to validate YAML before create() and by
 * `texplore describe` to document the plugin. */
typedef enum tx_param_type {
  TX_PARAM_INT = 1,
  TX_PARAM_REAL = 2,
  TX_PARAM_BOOL = 3,
  TX_PARAM_STRING = 4,
  TX_PARAM_INT_LIST = 5,
  TX_PARAM_REAL_LIST = 6,
  TX_PARAM_STRING_LIST = 7,
  TX_PARAM_NODE = 8 /* any YAML subtree, validated by the plugin itself */
} tx_param_type;

typedef struct tx_param_spec {
  uint32_t struct_size;
  const char* name;
  uint32_t type; /* a tx_param_type (enum-typed in 1.0, same layout) */
  const char* default_value; /* YAML text of the default; NULL = required */
  const char* description;
  uint8_t has_min, has_max; /* numeric bounds, inclusive; also list items */
  double min, max;
  const char* choices; /* for strings: "a|b|c", or NULL for free text */
} tx_param_spec;

/* ------------------------------------------------------------------ */
/* Shared value types                                                  */
/* ------------------------------------------------------------------ */

typedef struct tx_feature_spec {
  uint32_t struct_size;
  const char* name;
  double min, max;    /* reported bounds: discretisation, UCT tables */
  uint8_t is_integer; /* whole-valued feature stored as double */
} tx_feature_spec;

/* Everything an agent may know about an environment before acting. */
typedef struct tx_env_spec {
  uint32_t struct_size;
  const char* name;
  uint32_t num_features;
  const tx_feature_spec* features;
  uint32_t feature_stride; /* bytes between consecutive features */
  uint32_t num_actions;
  const char* const* action_names;
  double reward_min, reward_max; /* one-step reward bounds */
  double discount;               /* the discount the book used */
  uint8_t episodic;              /* 0 for continuing tasks */
  uint32_t max_steps;            /* the env's own episode cap; 0 = none */
  double action_rate_hz;         /* natural control rate; 0 = untimed */
  uint8_t has_realtime;          /* the real-time functions are offered */
} tx_env_spec;

/* One transition <s, h, a, s', r, terminal>. `history` holds the actions
 * taken before `action`, most recent first; history_length may be 0. */
typedef struct tx_experience {
  uint32_t struct_size;
  const double* state;
  const uint32_t* history;
  uint32_t history_length;
  uint32_t action;
  const double* next_state;
  double reward;
  uint8_t terminal;
} tx_experience;

/* One weighted outcome of a scalar prediction. Frozen layout. */
typedef struct tx_outcome {
  double value;
  double probability;
} tx_outcome;

typedef struct tx_step_result {
  uint32_t struct_size; /* set by the caller */
  double reward;
  uint8_t terminated; /* reached a terminal state of the MDP */
  uint8_t truncated;  /* stopped by a time limit, not terminal */
} tx_step_result;

/* Per-prediction statistics a model exposes to explorers. */
typedef struct tx_model_stats {
  uint32_t struct_size; /* set by the caller */
  uint32_t members;     /* ensemble size (1 for a single model) */
  double variance;      /* sum over features of the members' variance */
  double disagreement;  /* KL divergence summed over features and ordered
                         * member pairs, book Eq. 19 */
  double novelty;       /* normalised L1 distance to nearest training input */
  double visits;        /* training examples seen for this input (if known) */
} tx_model_stats;

typedef struct tx_model_sample {
  uint32_t struct_size; /* set by the caller */
  double reward;
  uint8_t terminal;
} tx_model_sample;

/* ------------------------------------------------------------------ */
/* Objects made by plugins, seen from another plugin                   */
/* ------------------------------------------------------------------ */

/* A handle to an object of any kind. `vtable` points at the kind's vtable
 * struct, `instance` is its `self`. `host_ref` belongs to the host: it keeps
 * the object's library loaded. Release it only with tx_host.destroy_object. */
typedef struct tx_object {
  uint32_t struct_size;
  uint32_t kind; /* a tx_kind (enum-typed in 1.0, same layout) */
  const void* vtable;
  void* instance;
  void* host_ref;
} tx_object;

struct tx_host;

typedef struct tx_create_args {
  uint32_t struct_size;
  const struct tx_host* host;
  const tx_param_node* params; /* the plugin's parameter map (maybe empty) */
  uint64_t seed;               /* the object's own random stream seed */
  const char* instance_name;   /* e.g. "agent.model", for messages */
  /* For models, planners and explorers: the environment they act in. */
  const tx_env_spec* env;
  uint32_t history_length; /* k, the number of past actions in inputs */
  /* For learners: the inputs they will see. */
  uint32_t num_inputs;
  const tx_feature_spec* inputs;
  uint32_t input_stride;
  /* "key=yaml-value" pairs applied over `params` before validation; lets a
   * forest pass its feature-drop probability down to its trees. */
  const char* const* overrides;
  uint32_t num_overrides;
} tx_create_args;

/* ------------------------------------------------------------------ */
/* Host services                                                       */
/* ------------------------------------------------------------------ */

typedef enum tx_log_level {
  TX_LOG_DEBUG = 0,
  TX_LOG_INFO = 1,
  TX_LOG_WARNING = 2,
  TX_LOG_ERROR = 3
} tx_log_level;

typedef struct tx_host {
  uint32_t struct_size;
  uint16_t abi_major, abi_minor;
  void* host_data; /* first argument of every service below */
  const tx_params_api* params;
  /* [any] Emit a log line attributed to `source`. */
  void (*log)(void* host_data, tx_log_level level, const char* source,
              const char* message);
  /* [any] Monotonic nanoseconds. Virtual (advancing per step) in the
   * deterministic mode, so plugins that consult it stay reproducible. */
  uint64_t (*now_ns)(void* host_data);
  /* [any] Initialise a random stream from a seed and a stream id; equal
   * inputs give equal streams, different ids independent streams. */
  void (*rng_init)(void* host_data, uint64_t seed, uint64_t stream,
                   tx_rng* out);
  /* [any] Create another plugin's object by kind and name, validating
   * args->params against its schema. On success *out is filled. */
  tx_status (*create_object)(void* host_data, tx_kind kind, const char* name,
                             const tx_create_args* args, tx_object* out,
                             tx_error* err);
  /* [const on src] Deep copy; the copy is independent of the original. */
  tx_status (*copy_object)(void* host_data, const tx_object* src,
                           tx_object* out, tx_error* err);
  /* [single] Destroy through the owning plugin and release its library. */
  void (*destroy_object)(void* host_data, tx_object* obj);
  /* 1.1 [any] A host extension by id (TX_HOST_EXT_*), NULL when absent.
   * Called as get_extension(host_data, id). */
  tx_get_extension_fn get_extension;
} tx_host;

/* Host extension TX_HOST_EXT_PLUGINS: what is loaded. */
#define TX_HOST_EXT_PLUGINS "org.texplore.host.plugins"
typedef struct tx_host_plugins_ext {
  uint32_t struct_size;
  /* [any] The factory of the loaded plugin `name`, NULL when none. Valid as
   * long as the host lives. Read it with the size rules (struct_size). */
  const struct tx_factory* (*find)(void* host_data, const char* name);
} tx_host_plugins_ext;

/* Host extension TX_HOST_EXT_LOADER: load a plugin library by path, as an
 * experiment file's `file:` key does (used for nested plugin choices). */
#define TX_HOST_EXT_LOADER "org.texplore.host.loader"
typedef struct tx_host_loader_ext {
  uint32_t struct_size;
  /* [any] Loads `path` (absolute, or relative to the current folder) unless
   * it is loaded already; refuses it as an explicit load would. */
  tx_status (*load_file)(void* host_data, const char* path, tx_error* err);
} tx_host_loader_ext;

/* ------------------------------------------------------------------ */
/* Vtables, one per kind. Every function takes the instance first.     */
/* ------------------------------------------------------------------ */

/* The members every vtable starts with, in this order, since 1.0: a host or
 * plugin destroys or copies an object of any kind through this prefix. */
typedef struct tx_object_header {
  uint32_t struct_size;
  /* [single] */
  void (*destroy)(void* self);
  /* [const] Independent deep copy. */
  tx_status (*copy)(const void* self, void** out, tx_error* err);
} tx_object_header;

/* Every vtable's first 1.1 member is `get_extension` (tx_get_extension_fn):
 * an object's extensions by id. It follows the kind's 1.0 functions, so its
 * offset differs per kind; a vtable too small for it has no extensions. */

typedef struct tx_env_vtable {
  uint32_t struct_size;
  /* [single] */
  void (*destroy)(void* self);
  /* [const] Independent deep copy (including the RNG and pending state). */
  tx_status (*copy)(const void* self, void** out, tx_error* err);
  /* [const] Valid for the object's lifetime. */
  const tx_env_spec* (*spec)(const void* self);
  /* [single] Start an episode from a start state drawn with `seed`;
   * writes num_features doubles to `observation`. */
  tx_status (*reset)(void* self, uint64_t seed, double* observation,
                     tx_error* err);
  /* [single] Apply `action`; an index >= num_actions is refused with
   * TX_ERR_INVALID_ARGUMENT and changes nothing. Before the first reset, and
   * after a step that terminated or truncated the episode, step is refused
   * with TX_ERR_STATE until the next reset. */
  tx_status (*step)(void* self, uint32_t action, double* observation,
                    tx_step_result* result, tx_error* err);
  /* [single] The book's seed experiences (possibly none). The array and the
   * vectors it points to stay valid until the next call or destroy. */
  tx_status (*seed_experiences)(void* self, const tx_experience** out,
                                uint32_t* count, uint32_t* stride,
                                tx_error* err);
  /* Real time (only when spec->has_realtime; NULL otherwise). The world
   * advances every 1/action_rate_hz seconds on its own clock and holds the
   * last submitted action when none arrives in time. */
  /* [single] Start the clock from the current state. */
  tx_status (*realtime_start)(void* self, tx_error* err);
  /* [any] Latch the action applied at the next tick. */
  tx_status (*realtime_submit)(void* self, uint32_t action, tx_error* err);
  /* [single] Block until a tick newer than *tick happened or `timeout_ns`
   * passed. On a tick: *ticked = 1, writes its observation, result and the
   * action it applied, and sets *tick to its number. On timeout: *ticked = 0
   * and nothing else is written. */
  tx_status (*realtime_wait)(void* self, uint64_t timeout_ns, uint64_t* tick,
                             double* observation, tx_step_result* result,
                             uint32_t* applied_action, uint8_t* ticked,
                             tx_error* err);
  /* [single] Stop the clock; the env is then stepped by `step` again. */
  void (*realtime_stop)(void* self);
  /* 1.1 [any] Extensions (may be NULL: none). */
  tx_get_extension_fn get_extension;
} tx_env_vtable;

typedef struct tx_learner_vtable {
  uint32_t struct_size;
  void (*destroy)(void* self);                                     /* [single] */
  tx_status (*copy)(const void* self, void** out, tx_error* err);  /* [const]  */
  /* [single] Train on `count` examples: inputs row-major (count x
   * num_inputs), outputs one scalar each. */
  tx_status (*update)(void* self, const double* inputs, const double* outputs,
                      uint32_t count, tx_error* err);
  /* [const] Distribution over the output for `input`. If more than
   * `capacity` outcomes exist, returns TX_ERR_BUFFER_TOO_SMALL with *count
   * set to the number needed. An untrained learner returns *count = 0. */
  tx_status (*predict)(const void* self, const double* input,
                       tx_outcome* outcomes, uint32_t capacity,
                       uint32_t* count, tx_error* err);
  /* [const] One draw from the predicted distribution (a forest asks one
   * randomly chosen member). *ok = 0 when the learner has no prediction. */
  tx_status (*sample)(const void* self, const double* input, tx_rng* rng,
                      double* out, uint8_t* ok, tx_error* err);
  /* [const] Optional (NULL = a single learner): ensemble size. */
  uint32_t (*num_members)(const void* self);
  /* [const] Optional (NULL = a single learner, member 0 is predict): as
   * predict, for one member. */
  tx_status (*predict_member)(const void* self, uint32_t member,
                              const double* input, tx_outcome* outcomes,
                              uint32_t capacity, uint32_t* count,
                              tx_error* err);
  /* 1.1 [any] Extensions (may be NULL: none). */
  tx_get_extension_fn get_extension;
} tx_learner_vtable;

typedef struct tx_model_vtable {
  uint32_t struct_size;
  void (*destroy)(void* self);                                     /* [single] */
  tx_status (*copy)(const void* self, void** out, tx_error* err);  /* [const]  */
  /* [single] Learn from experiences (seed experiences arrive here too). */
  tx_status (*update)(void* self, const tx_experience* experiences,
                      uint32_t count, uint32_t stride, tx_error* err);
  /* [const] Sample <s', r, terminal> for (s, h, a); history most recent
   * first, history_length <= the k given at create. *known = 0 when the
   * model has no prediction (then nothing else is written). */
  tx_status (*sample)(const void* self, const double* state,
                      const uint32_t* history, uint32_t history_length,
                      uint32_t action, tx_rng* rng, double* next_state,
                      tx_model_sample* out, uint8_t* known, tx_error* err);
  /* [const] Statistics of the prediction for (s, h, a). */
  tx_status (*stats)(const void* self, const double* state,
                     const uint32_t* history, uint32_t history_length,
                     uint32_t action, tx_model_stats* out, tx_error* err);
  /* [const] Optional (NULL or TX_ERR_UNSUPPORTED): the full distribution,
   * for exact planners. Each outcome is written as (num_features + 3)
   * doubles: probability, reward, terminal (0/1), s'[0..n-1]. Capacity and
   * *count are in outcomes; TX_ERR_BUFFER_TOO_SMALL as for learners. */
  tx_status (*distribution)(const void* self, const double* state,
                            const uint32_t* history, uint32_t history_length,
                            uint32_t action, double* outcomes,
                            uint32_t capacity, uint32_t* count,
                            tx_error* err);
  /* 1.1 [any] Extensions (may be NULL: none). */
  tx_get_extension_fn get_extension;
} tx_model_vtable;

/* Work limits for one planning call. The call ends at whichever limit it
 * meets first; at least one limit must be set. */
typedef struct tx_plan_budget {
  uint32_t struct_size;
  uint64_t max_rollouts; /* 0 = no limit */
  uint64_t deadline_ns;  /* absolute, on tx_host.now_ns; 0 = no deadline */
  /* 1.1 [any] Optional (NULL = none): an anytime planner polls it between
   * rollouts and returns soon after it answers nonzero. */
  uint8_t (*should_stop)(void* stop_data);
  void* stop_data;
} tx_plan_budget;

typedef struct tx_planner_vtable {
  uint32_t struct_size;
  void (*destroy)(void* self);                                     /* [single] */
  tx_status (*copy)(const void* self, void** out, tx_error* err);  /* [const]  */
  /* [any] Improve the values around (s, h) on `model` within `budget`.
   * Concurrent calls on one planner are allowed (parallel rollouts); the
   * caller keeps `model` alive for the duration of the call. `explorer`
   * (may be NULL) adds its planning reward bonus. *rollouts = work done. */
  tx_status (*plan)(void* self, const tx_object* model,
                    const tx_object* explorer, const double* state,
                    const uint32_t* history, uint32_t history_length,
                    const tx_plan_budget* budget, tx_rng* rng,
                    uint64_t* rollouts, tx_error* err);
  /* [any] Current action values at (s, h): writes num_actions doubles. */
  tx_status (*action_values)(const void* self, const double* state,
                             const uint32_t* history, uint32_t history_length,
                             double* values, tx_error* err);
  /* [any] Optional (NULL = nothing to do): the model changed; lower
   * confidence (UCT-RESET, Alg. A.2). */
  void (*model_changed)(void* self);
  /* 1.1 [any] Extensions (may be NULL: none). */
  tx_get_extension_fn get_extension;
} tx_planner_vtable;

typedef struct tx_explorer_vtable {
  uint32_t struct_size;
  void (*destroy)(void* self);                                     /* [single] */
  tx_status (*copy)(const void* self, void** out, tx_error* err);  /* [const]  */
  /* [const] Pick the action from the action values at state s. */
  tx_status (*choose)(const void* self, const double* state,
                      const double* values, uint32_t num_actions, tx_rng* rng,
                      uint32_t* action, tx_error* err);
  /* [const] Optional (NULL or TX_ERR_UNSUPPORTED = none): reward bonus added during planning. */
  tx_status (*planning_bonus)(const void* self, const tx_model_stats* stats,
                              double* bonus, tx_error* err);
  /* [single] Optional (NULL = ignore): feedback at the end of an episode.
   * The caller makes sure no [const] call on this explorer is in flight. */
  void (*episode_end)(void* self, double episode_return);
  /* 1.1 [any] Extensions (may be NULL: none). */
  tx_get_extension_fn get_extension;
} tx_explorer_vtable;

/* ------------------------------------------------------------------ */
/* Extensions for targeted exploration (1.2)                           */
/* ------------------------------------------------------------------ */

/* A thread-safety tag of its own for the explorer functions the host calls
 * while acting:
 *   [act]  called only by the thread that acts (the one calling choose),
 *          never concurrently with itself, another [act] function or
 *          episode_end; it may mutate the explorer and may run while
 *          planning threads make [const] calls on it (planning_bonus, the
 *          planning rewards below), so whatever those read the explorer
 *          synchronises itself. In the sequential architecture and in
 *          deterministic RTMBA nothing else runs meanwhile. */

/* Bits naming the statistics of tx_model_stats. */
#define TX_STATS_VARIANCE 0x1u     /* tx_model_stats.variance     */
#define TX_STATS_DISAGREEMENT 0x2u /* tx_model_stats.disagreement */
#define TX_STATS_NOVELTY 0x4u      /* tx_model_stats.novelty      */
#define TX_STATS_VISITS 0x8u       /* tx_model_stats.visits       */

/* Model extension TX_MODEL_EXT_STATS: which statistics this object fills
 * with a meaningful value (a forest's disagreement, not a single tree's
 * constant 0). A model without it states nothing, and a host refuses it to
 * an explorer that needs a statistic. */
#define TX_MODEL_EXT_STATS "org.texplore.model.stats"
typedef struct tx_model_stats_ext {
  uint32_t struct_size;
  /* [const] TX_STATS_* bits; fixed for the object's life. */
  uint32_t (*provided)(const void* self);
} tx_model_stats_ext;

/* Model extension TX_MODEL_EXT_MEMBERS: the hypotheses an ensemble model
 * aggregates, one at a time (a forest's trees: book Algs. 5.1 and 5.2). */
#define TX_MODEL_EXT_MEMBERS "org.texplore.model.members"
typedef struct tx_model_members_ext {
  uint32_t struct_size;
  /* [const] The number of members, >= 1; fixed for the object's life. */
  uint32_t (*num_members)(const void* self);
  /* [const] As tx_model_vtable.sample, from member `member` alone (every
   * learner of the model answers from its own member `member`). An index
   * >= num_members is refused with TX_ERR_INVALID_ARGUMENT. */
  tx_status (*sample_member)(const void* self, uint32_t member,
                             const double* state, const uint32_t* history,
                             uint32_t history_length, uint32_t action,
                             tx_rng* rng, double* next_state,
                             tx_model_sample* out, uint8_t* known,
                             tx_error* err);
} tx_model_members_ext;

/* One simulated step a planner asks an explorer to reward. */
typedef struct tx_planning_step {
  uint32_t struct_size; /* set by the planner */
  const double* state;
  const uint32_t* history; /* most recent first */
  uint32_t history_length;
  uint32_t action;
  const double* next_state;
  double reward; /* the model's (task) reward of the step */
  uint8_t terminal;
  /* The model's statistics of (state, history, action); NULL when the
   * explorer asked for none (stats_needed 0). */
  const tx_model_stats* stats;
} tx_planning_step;

/* The reward the planner uses for a step: task_weight * step->reward +
 * intrinsic. Filled by the explorer; struct_size is set by the planner.
 * ends (0 unless set): the planner treats the step as the last one of the
 * simulated trajectory, as if the model had predicted a terminal state: its
 * reward counts, nothing after it does. An explorer sets it where its
 * intrinsic reward is paid once, R-MAX's absorbing "unknown" state-action
 * (a model that predicts a self-loop there would otherwise pay it on every
 * step of the loop, since no count grows while planning). */
typedef struct tx_planning_reward {
  uint32_t struct_size;
  double task_weight; /* 1: keep the task reward, 0: replace it */
  double intrinsic;
  uint8_t ends;
} tx_planning_reward;

/* Explorer extension TX_EXPLORER_EXT_PLANNING_REWARD: the reward of every
 * simulated step, in place of the planning_bonus (a planner declaring
 * TX_FEATURE_PLANNER_PLANNING_REWARD uses this instead of planning_bonus
 * when both are offered). */
#define TX_EXPLORER_EXT_PLANNING_REWARD "org.texplore.explorer.planning_reward"
typedef struct tx_explorer_planning_reward_ext {
  uint32_t struct_size;
  /* [const] The TX_STATS_* bits reward() reads from step->stats (0: the
   * planner may pass NULL and skip the model's stats); fixed for life. */
  uint32_t (*stats_needed)(const void* self);
  /* [const] */
  tx_status (*reward)(const void* self, const tx_planning_step* step,
                      tx_planning_reward* out, tx_error* err);
} tx_explorer_planning_reward_ext;

/* Explorer extension TX_EXPLORER_EXT_OBJECTIVES: the explorer chooses from
 * several value functions, each planned on a reward of its own (book Alg.
 * 6.1's exploit and explore policies, Alg. 6.4's strategy policies). The
 * host plans every objective with a planner of its own and passes the
 * planner an explorer view whose planning reward is the objective's.
 * Objective 0 should be what planning_bonus / the planning reward describe,
 * so that a host without this extension plans something sensible. */
#define TX_EXPLORER_EXT_OBJECTIVES "org.texplore.explorer.objectives"
typedef struct tx_explorer_objectives_ext {
  uint32_t struct_size;
  /* [const] >= 1; fixed for the object's life. */
  uint32_t (*num_objectives)(const void* self);
  /* [const] As tx_explorer_planning_reward_ext, per objective. */
  uint32_t (*stats_needed)(const void* self, uint32_t objective);
  tx_status (*reward)(const void* self, uint32_t objective,
                      const tx_planning_step* step, tx_planning_reward* out,
                      tx_error* err);
  /* [act] The action at `state` from the values of every objective:
   * values[objective * num_actions + a]. Replaces choose for this host. */
  tx_status (*act)(void* self, const double* state, const double* values,
                   uint32_t num_objectives, uint32_t num_actions, tx_rng* rng,
                   uint32_t* action, tx_error* err);
} tx_explorer_objectives_ext;

/* Explorer extension TX_EXPLORER_EXT_OBSERVER: every real experience, right
 * after the step (in RTMBA with a real-time env, the action the env
 * applied). */
#define TX_EXPLORER_EXT_OBSERVER "org.texplore.explorer.observer"
typedef struct tx_explorer_observer_ext {
  uint32_t struct_size;
  /* [act] */
  tx_status (*observe)(void* self, const tx_experience* experience,
                       tx_error* err);
} tx_explorer_observer_ext;

/* Explorer extension TX_EXPLORER_EXT_MODEL_VIEW: the view of the model the
 * explorer wants planned on instead of the model itself. The host builds
 * the view from the model's TX_MODEL_EXT_MEMBERS (and refuses a model
 * without it). */
#define TX_EXPLORER_EXT_MODEL_VIEW "org.texplore.explorer.model_view"
typedef enum tx_model_view_kind {
  TX_MODEL_VIEW_AGGREGATE = 0, /* the model itself (book Eq. 16)          */
  /* One member's predictions alone, the member the explorer names (book
   * Alg. 5.1: one tree per episode). */
  TX_MODEL_VIEW_MEMBER = 1,
  /* Every member as its own set of the actions: the planner plans over
   * members x actions, planning action p meaning action p mod |A| of member
   * p / |A|, and the host merges the values by max over members (book Alg.
   * 5.2 and Eqs. 10-12, BOSS's optimistic merge). */
  TX_MODEL_VIEW_OPTIMISTIC = 2
} tx_model_view_kind;
typedef struct tx_explorer_model_view_ext {
  uint32_t struct_size;
  /* [const] A tx_model_view_kind; fixed for the object's life. */
  uint32_t (*kind)(const void* self);
  /* [const] For TX_MODEL_VIEW_MEMBER: the member to plan on now, given the
   * model's member count; it may change only in episode_end (after which
   * the host tells the planners that their model changed). */
  tx_status (*member)(const void* self, uint32_t num_members, uint32_t* member,
                      tx_error* err);
} tx_explorer_model_view_ext;

/* Explorer extension TX_EXPLORER_EXT_STRATEGIES: an explorer that chooses
 * among strategies by learnt weights (book Alg. 6.3) shows them, e.g. to
 * record or plot them (Fig. 6.13). */
#define TX_EXPLORER_EXT_STRATEGIES "org.texplore.explorer.strategies"
typedef struct tx_explorer_strategies_ext {
  uint32_t struct_size;
  /* [const] Fixed for the object's life. */
  uint32_t (*num_strategies)(const void* self);
  /* [const] Valid as long as the object; NULL for an index out of range. */
  const char* (*strategy_name)(const void* self, uint32_t strategy);
  /* [act] Strategy `strategy`'s weight now (NaN out of range), and the
   * strategy followed now. */
  double (*weight)(const void* self, uint32_t strategy);
  uint32_t (*current)(const void* self);
} tx_explorer_strategies_ext;

/* Planner extension TX_PLANNER_EXT_OBSERVER (1.3): a planner that also
 * learns from the real experience itself, not only from the model: a
 * model-free learner (Q-learning, SARSA(lambda); its plan() may then do
 * nothing) or Dyna (direct updates here, simulated ones in plan()). */
#define TX_PLANNER_EXT_OBSERVER "org.texplore.planner.observer"
typedef struct tx_planner_observer_ext {
  uint32_t struct_size;
  /* [any] Every real experience, in the order they happened, right after
   * the step; it may run while plan() runs on other threads. */
  tx_status (*observe)(void* self, const tx_experience* experience,
                       tx_error* err);
  /* [any] Optional (NULL): the episode ended, after its last observe (also
   * when it was cut by a step limit, which no experience marks). */
  void (*episode_end)(void* self);
} tx_planner_observer_ext;

/* ------------------------------------------------------------------ */
/* Measuring a model against the domain (1.4)                          */
/* ------------------------------------------------------------------ */

/* Env extension TX_ENV_EXT_TRUE_MODEL: the domain's own dynamics, offered by
 * a simulated env so that a host can score a learned model against them
 * (the book's Fig. 6.8: the variational distance between the model's and
 * the domain's next-state distributions at randomly sampled state-actions).
 * Both functions leave the env's episode alone. */
#define TX_ENV_EXT_TRUE_MODEL "org.texplore.env.true_model"
typedef struct tx_env_true_model_ext {
  uint32_t struct_size;
  /* [const] The most outcomes sample_transitions writes; fixed for the
   * object's life, >= 1. */
  uint32_t (*max_outcomes)(const void* self);
  /* [const] Draws a state of the domain with `rng`, by the env's own
   * measure (the states an episode can be in, e.g. uniform over a grid's
   * free cells and its objects' configurations), writes its observation to
   * `state` (num_features doubles) and the true distribution of the next
   * observation after `action` from it to `outcomes`: (num_features + 3)
   * doubles per outcome as tx_model_vtable.distribution (probability,
   * reward, terminal 0/1, s'), at most max_outcomes of them, *count set;
   * outcomes with equal observations may repeat (a reader sums them). */
  tx_status (*sample_transitions)(const void* self, tx_rng* rng,
                                  uint32_t action, double* state,
                                  double* outcomes, uint32_t* count,
                                  tx_error* err);
} tx_env_true_model_ext;

/* Model extension TX_MODEL_EXT_PROBABILITY: the probability the model gives
 * to one next state, which a model whose full distribution is too large to
 * list (a product over many features) can still compute. */
#define TX_MODEL_EXT_PROBABILITY "org.texplore.model.probability"
typedef struct tx_model_probability_ext {
  uint32_t struct_size;
  /* [const] The probability that (s, h, a) leads to `next_state`
   * (num_features doubles; each feature equal within 1e-9 of an outcome's),
   * whatever the reward and terminal flag. *known = 0 (and nothing else
   * written) when the model has no prediction for (s, h, a). */
  tx_status (*next_state_probability)(const void* self, const double* state,
                                      const uint32_t* history,
                                      uint32_t history_length, uint32_t action,
                                      const double* next_state,
                                      double* probability, uint8_t* known,
                                      tx_error* err);
} tx_model_probability_ext;

/* ------------------------------------------------------------------ */
/* The model's error on real experience (1.5)                          */
/* ------------------------------------------------------------------ */

/* Explorer extension TX_EXPLORER_EXT_PREDICTION_ERROR: every real
 * experience together with the model's error on it, measured before the
 * model learns from it: 1 - P(next_state | state, history, action), the
 * probability the model gave to the next state that happened (its
 * TX_MODEL_EXT_PROBABILITY, else its full distribution); 1 when the model
 * has no prediction there. The host refuses, before the first step, an
 * explorer wanting them with a model that offers neither. Called on the
 * acting thread right before the observer's observe (if offered). */
#define TX_EXPLORER_EXT_PREDICTION_ERROR "org.texplore.explorer.prediction_error"
typedef struct tx_explorer_prediction_error_ext {
  uint32_t struct_size;
  /* [const] Whether this object wants the errors (1) or not (0), fixed for
   * its life: an explorer that only forwards them to explorers it holds
   * says whether any of those wants them. The host asks once, before the
   * first step; when 0 it never calls observe_error and needs nothing of
   * the model for it. */
  uint8_t (*wanted)(const void* self);
  /* [act] error in [0, 1]. */
  tx_status (*observe_error)(void* self, const tx_experience* experience,
                             double error, tx_error* err);
} tx_explorer_prediction_error_ext;

/* ------------------------------------------------------------------ */
/* Library descriptor and entry point                                  */
/* ------------------------------------------------------------------ */

typedef struct tx_factory {
  uint32_t struct_size;
  uint32_t kind;           /* a tx_kind (enum-typed in 1.0, same layout) */
  const char* name;        /* unique across all loaded plugins */
  const char* version;     /* the plugin's own version, "MAJOR.MINOR.PATCH" */
  const char* description; /* one paragraph; says where it departs from the book */
  uint32_t num_params;
  const tx_param_spec* params;
  uint32_t param_stride;
  const void* vtable; /* the kind's vtable */
  /* [any] Make an instance. Parameters were validated against the schema;
   * the plugin still refuses semantic errors naming the key. */
  tx_status (*create)(const tx_create_args* args, void** instance,
                      tx_error* err);
  /* 1.1: a stable reverse-DNS id that outlives renames, e.g.
   * "org.texplore.env.mountain_car" (NULL: none given). */
  const char* id;
  /* 1.1: feature ids the plugin offers (TX_FEATURE_* or its own). */
  uint32_t num_features;
  const char* const* features;
} tx_factory;

typedef struct tx_library {
  uint32_t struct_size;
  uint16_t abi_major, abi_minor; /* the ABI the plugin was built against */
  const char* library_name;
  uint32_t num_factories;
  const tx_factory* factories;
  uint32_t factory_stride;
} tx_library;

/* The one exported symbol. Called with the host's services; returns the
 * library descriptor, or NULL with `err` filled (e.g. when host->abi_major
 * differs from the plugin's). Must not be called concurrently. */
typedef const tx_library* (*tx_entry_fn)(const tx_host* host, tx_error* err);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* TEXPLORE_ABI_H */
