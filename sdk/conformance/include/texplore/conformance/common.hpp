// Shared machinery of the texplore conformance checks (see checks.hpp):
// what a check runs on (Subject), the Runtime that loads the plugins, and the
// helpers every kind's checks use. Needs no test framework.
//
// The checks load plugins through the real ABI with texplore::Runtime, the
// same loader the `texplore` host uses. Where the Runtime looks:
//  - the built-in folder next to the executable (../lib/texplore/plugins),
//  - the folders in the environment variable TEXPLORE_PLUGIN_PATH (':'-separated),
//  - the folders in the macro TEXPLORE_CONFORMANCE_PLUGIN_PATH, when the
//    target defines it (':'-separated string literal), and
//  - whatever a program adds to texplore::conformance::runtime_options()
//    before the first check runs (e.g. from a static initialiser).
// Every target that includes this header must see the same definition of
// TEXPLORE_CONFORMANCE_PLUGIN_PATH in all its translation units.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "texplore/conformance/report.hpp"
#include "texplore/core/param_tree.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace texplore {
namespace conformance {

// The key every suite adds to a plugin's parameters, expecting a refusal.
constexpr const char* kUnknownKey = "definitely_not_a_param";
// Threads used by the concurrent-query checks (meant to run under TSan).
constexpr int kThreads = 4;

// A plugin's parameters as YAML text, and how messages name their origin.
struct ParamText {
  std::string yaml = "{}";
  std::string origin;  // e.g. the file they came from; "" = "conformance(<plugin>)"
  ParamText() = default;
  // Implicit, so the suites' macros take plain YAML strings.
  ParamText(const char* text) : yaml(text) {}
  ParamText(std::string text, std::string from = "") : yaml(std::move(text)), origin(std::move(from)) {}
};

// How much work the checks do. The defaults are the full suite; a run over
// many plugins may scale the step, draw and example counts down (each check
// keeps a floor that its statistics need) and use fewer threads.
struct Workload {
  int threads = kThreads;
  double scale = 1.0;
  uint32_t count(uint32_t full, uint32_t at_least = 1) const {
    const double n = std::ceil(full * scale);
    return std::max(at_least, static_cast<uint32_t>(std::min<double>(n, full)));
  }
};

// What a suite checks: one plugin with its parameters and, for the kinds that
// need them, the environment (models, planners, explorers), the model
// (planners), the history length k (models) and the number of inputs
// (learners) it is checked with.
struct Subject {
  std::string name;
  ParamText params;
  std::string env = "two_rooms";
  ParamText env_params;
  std::string model = "tabular_model";
  ParamText model_params;
  uint32_t history_length = 0;
  uint32_t num_inputs = 3;
  Workload workload;
};

inline std::vector<std::string> split_path_list(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream ss(text);
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.push_back(item);
  return out;
}

// Options of the shared Runtime; change them before the first check runs.
inline Runtime::Options& runtime_options() {
  static Runtime::Options options = [] {
    Runtime::Options o;
#ifdef TEXPLORE_CONFORMANCE_PLUGIN_PATH
    for (auto& dir : split_path_list(TEXPLORE_CONFORMANCE_PLUGIN_PATH)) o.extra_paths.push_back(dir);
#endif
    return o;
  }();
  return options;
}

// One Runtime per process, shared by every check.
inline Runtime& runtime() {
  static Runtime rt(runtime_options());
  return rt;
}

// The loaded plugin `name` of `kind`; ends the check (with what the Runtime
// saw) when there is none.
inline const PluginInfo& require_plugin(Report& report, tx_kind kind, const std::string& name) {
  const PluginInfo* info = runtime().find(name);
  if (info == nullptr) {
    std::string known, problems, paths;
    for (const auto& p : runtime().plugins()) known += " " + p.name;
    for (const auto& p : runtime().problems()) problems += "; " + p;
    for (const auto& p : runtime().search_paths()) paths += " " + p;
    TEXPLORE_REQUIRE(report, false) << "plugin '" << name << "' was not found (set TEXPLORE_PLUGIN_PATH to the "
                                    << "folder that holds its .so). Search path:" << paths
                                    << ". Loaded:" << (known.empty() ? " none" : known)
                                    << ". Problems:" << (problems.empty() ? " none" : problems.substr(1));
  }
  TEXPLORE_REQUIRE(report, info->kind == kind)
      << "plugin '" << name << "' is a " << kind_name(info->kind) << ", expected a " << kind_name(kind);
  return *info;
}

// What a check needs to create one object.
struct Recipe {
  std::string name;
  std::string params_yaml;
  std::string params_origin;  // how messages name the YAML; "" = "conformance(<name>)"
  uint64_t seed = 1;
  const tx_env_spec* env = nullptr;
  uint32_t history_length = 0;
  std::vector<tx::Feature> inputs;
  std::vector<std::string> overrides;  // "key=yaml" applied on top of params
};

inline tx::Object create(tx_kind kind, const Recipe& r) {
  CreateRequest req;
  const std::string origin = r.params_origin.empty() ? "conformance(" + r.name + ")" : r.params_origin;
  auto tree = parse_param_text(r.params_yaml.empty() ? "{}" : r.params_yaml, origin);
  req.params = apply_overrides(tree, r.overrides, origin);
  req.seed = r.seed;
  req.instance_name = "conformance." + r.name;
  req.env = r.env;
  req.history_length = r.history_length;
  req.inputs = r.inputs;
  return runtime().create(kind, r.name, req);
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline std::string yaml_number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// Runs `body(thread_index)` on `threads` threads at once and joins them.
template <class Body>
void run_concurrently(int threads, Body body) {
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(threads));
  for (int t = 0; t < threads; ++t) pool.emplace_back([&body, t] { body(t); });
  for (auto& th : pool) th.join();
}

// Expects `f` to throw a tx::Error with `status` (unless TX_OK is given,
// meaning any status) whose message contains `word`.
template <class F>
void expect_refused(Report& report, F&& f, tx_status status, const std::string& word, const std::string& what) {
  try {
    f();
    TEXPLORE_FAIL(report) << what << ": was accepted";
  } catch (const tx::Error& e) {
    if (status != TX_OK) {
      TEXPLORE_EXPECT_CMP(report, e.status(), ==, status) << what << ": " << e.what();
    }
    TEXPLORE_EXPECT(report, contains(e.what(), word))
        << what << ": the message does not mention '" << word << "': " << e.what();
  }
}

inline bool finite_all(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// A stand-in for the spec of the environment a learner is trained in.
inline std::vector<tx::Feature> grid_inputs(uint32_t n) {
  std::vector<tx::Feature> f;
  for (uint32_t i = 0; i < n; ++i) f.push_back({"x" + std::to_string(i), 0.0, 9.0, true});
  return f;
}

// Owns an environment and the spec models/planners/explorers are made for.
struct EnvHandle {
  EnvHandle() = default;
  EnvHandle(EnvHandle&&) = default;
  EnvHandle& operator=(EnvHandle&&) = default;
  EnvHandle(const EnvHandle&) = delete;  // spec_c points into `object`
  EnvHandle& operator=(const EnvHandle&) = delete;

  tx::Object object;
  tx::EnvSpec spec;
  const tx_env_spec* spec_c = nullptr;  // valid while `object` lives

  static EnvHandle make(const std::string& name, const ParamText& params, uint64_t seed = 1) {
    EnvHandle h;
    Recipe r;
    r.name = name;
    r.params_yaml = params.yaml;
    r.params_origin = params.origin;
    r.seed = seed;
    h.object = create(TX_KIND_ENV, r);
    tx::EnvRef e(h.object);
    h.spec_c = e.spec_c();
    h.spec = e.spec();
    return h;
  }
};

// The environment a model, planner or explorer is checked in.
inline EnvHandle make_env(Report& report, const std::string& name, const ParamText& params, uint64_t seed) {
  require_plugin(report, TX_KIND_ENV, name);
  return EnvHandle::make(name, params, seed);
}

// Random-action experience with a k-action history (most recent first,
// padded with action 0 at the start of an episode), resetting when an
// episode ends.
inline std::vector<tx::Experience> collect_experiences(const EnvHandle& env, uint32_t k, uint32_t steps,
                                                       uint64_t seed) {
  tx::EnvRef e(env.object);
  const uint32_t nf = env.spec.num_features();
  const uint32_t na = env.spec.num_actions();
  tx::Rng rng(seed, 77);
  std::vector<double> obs(nf), next(nf);
  uint64_t episode = 0;
  e.reset(tx::derive_seed(seed, episode), obs.data());
  std::vector<uint32_t> history(k, 0);
  std::vector<tx::Experience> out;
  for (uint32_t i = 0; i < steps; ++i) {
    const uint32_t a = rng.index(na);
    const tx::StepResult r = e.step(a, next.data());
    tx::Experience x;
    x.state = obs;
    x.history = history;
    x.action = a;
    x.next_state = next;
    x.reward = r.reward;
    x.terminal = r.terminated;
    out.push_back(std::move(x));
    if (k > 0) {
      history.pop_back();
      history.insert(history.begin(), a);
    }
    obs = next;
    if (r.terminated || r.truncated) {
      e.reset(tx::derive_seed(seed, ++episode), obs.data());
      std::fill(history.begin(), history.end(), 0u);
    }
  }
  return out;
}

// The Recipe that creates the subject itself: its kind's context (an env's
// spec, a learner's inputs) comes from `env` (may be null for envs and
// learners).
inline Recipe subject_recipe(tx_kind kind, const Subject& s, const EnvHandle* env, uint64_t seed = 1) {
  Recipe r;
  r.name = s.name;
  r.params_yaml = s.params.yaml;
  r.params_origin = s.params.origin;
  r.seed = seed;
  if (kind == TX_KIND_LEARNER) r.inputs = grid_inputs(s.num_inputs);
  if (env && kind != TX_KIND_ENV && kind != TX_KIND_LEARNER) r.env = env->spec_c;
  if (kind == TX_KIND_MODEL) r.history_length = s.history_length;
  return r;
}

// One object of the subject, with the environment it was made for.
struct Instance {
  EnvHandle env;  // empty for envs and learners
  tx::Object object;
};

inline Instance make_instance(Report& report, tx_kind kind, const Subject& s, uint64_t seed = 1) {
  require_plugin(report, kind, s.name);
  Instance in;
  if (kind != TX_KIND_ENV && kind != TX_KIND_LEARNER) in.env = make_env(report, s.env, s.env_params, 3);
  in.object = create(kind, subject_recipe(kind, s, in.env.spec_c ? &in.env : nullptr, seed));
  return in;
}

}  // namespace conformance
}  // namespace texplore
