// Shared machinery of the texplore conformance suites (see conformance.hpp).
//
// The suites load plugins through the real ABI with texplore::Runtime, the
// same loader the `texplore` host uses. Where the Runtime looks:
//  - the built-in folder next to the test executable (../lib/texplore/plugins),
//  - the folders in the environment variable TEXPLORE_PLUGIN_PATH (':'-separated),
//  - the folders in the macro TEXPLORE_CONFORMANCE_PLUGIN_PATH, when the test
//    target defines it (':'-separated string literal), and
//  - whatever a test adds to texplore::conformance::runtime_options() before
//    the first suite runs (e.g. from a static initialiser).
// Every test target that includes this header must see the same definition of
// TEXPLORE_CONFORMANCE_PLUGIN_PATH in all its translation units.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "texplore/core/param_tree.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace texplore {
namespace conformance {

// The key every suite adds to a plugin's parameters, expecting a refusal.
constexpr const char* kUnknownKey = "definitely_not_a_param";
// Threads used by the concurrent-query checks (meant to run under TSan).
constexpr int kThreads = 4;

inline std::vector<std::string> split_path_list(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream ss(text);
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.push_back(item);
  return out;
}

// Options of the shared Runtime; change them before the first suite runs.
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

// One Runtime per test process, shared by every suite.
inline Runtime& runtime() {
  static Runtime rt(runtime_options());
  return rt;
}

// Fails the current test (with what the Runtime saw) when `name` is not loaded.
inline const PluginInfo* require_plugin(tx_kind kind, const std::string& name) {
  const PluginInfo* info = runtime().find(name);
  if (info == nullptr) {
    std::string known, problems;
    for (const auto& p : runtime().plugins()) known += " " + p.name;
    for (const auto& p : runtime().problems()) problems += "\n  " + p;
    std::string paths;
    for (const auto& p : runtime().search_paths()) paths += " " + p;
    ADD_FAILURE() << "plugin '" << name << "' was not found. Search path:" << paths
                  << "\nLoaded:" << (known.empty() ? " none" : known)
                  << "\nProblems:" << (problems.empty() ? " none" : problems)
                  << "\nSet TEXPLORE_PLUGIN_PATH to the folder that holds its .so.";
    return nullptr;
  }
  EXPECT_EQ(info->kind, kind) << "plugin '" << name << "' is a " << kind_name(info->kind)
                              << ", expected a " << kind_name(kind);
  return info;
}

// What a suite needs to create one object.
struct Recipe {
  std::string name;
  std::string params_yaml;
  uint64_t seed = 1;
  const tx_env_spec* env = nullptr;
  uint32_t history_length = 0;
  std::vector<tx::Feature> inputs;
  std::vector<std::string> overrides;  // "key=yaml" applied on top of params_yaml
};

inline tx::Object create(tx_kind kind, const Recipe& r) {
  CreateRequest req;
  const std::string origin = "conformance(" + r.name + ")";
  auto tree = parse_param_text(r.params_yaml, origin);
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

// Values of a parameter that its schema must refuse.
inline std::vector<std::string> bad_values(const tx::ParamDef& d) {
  std::vector<std::string> v;
  switch (d.type) {
    case TX_PARAM_INT:
    case TX_PARAM_REAL: {
      v.push_back("definitely_not_a_number");
      const bool is_int = d.type == TX_PARAM_INT;
      if (d.has_min && std::isfinite(d.min))
        v.push_back(yaml_number(is_int ? std::floor(d.min) - 1
                                       : d.min - std::max(1.0, std::fabs(d.min))));
      if (d.has_max && std::isfinite(d.max))
        v.push_back(yaml_number(is_int ? std::ceil(d.max) + 1
                                       : d.max + std::max(1.0, std::fabs(d.max))));
      break;
    }
    case TX_PARAM_BOOL:
      v.push_back("definitely_not_a_bool");
      break;
    case TX_PARAM_STRING:
      if (!d.choices.empty()) v.push_back("definitely_not_a_choice");
      break;
    case TX_PARAM_INT_LIST:
    case TX_PARAM_REAL_LIST:
      v.push_back("[definitely_not_a_number]");
      v.push_back("{not: a_list}");
      break;
    case TX_PARAM_STRING_LIST:
      v.push_back("{not: a_list}");
      break;
    case TX_PARAM_NODE:  // validated by the plugin; no generic wrong value
      break;
  }
  return v;
}

// An unknown key is refused with a tx::Error whose one-line message names it.
inline void check_unknown_key_refused(tx_kind kind, const Recipe& base) {
  ASSERT_NE(require_plugin(kind, base.name), nullptr);
  {
    Recipe r = base;
    r.overrides.push_back(std::string(kUnknownKey) + "=1");
    try {
      tx::Object o = create(kind, r);
      ADD_FAILURE() << base.name << ": accepted the unknown parameter '" << kUnknownKey << "'";
    } catch (const tx::Error& e) {
      EXPECT_TRUE(contains(e.what(), kUnknownKey))
          << base.name << ": the refusal of an unknown key does not name it: " << e.what();
      EXPECT_EQ(e.status(), TX_ERR_PARAMETER) << e.what();
      EXPECT_FALSE(contains(e.what(), "\n")) << "not a one-line message: " << e.what();
    }
  }
}

// Every value the schema rules out (wrong type, out of range, not one of the
// choices) is refused with a message naming the key.
inline void check_bad_values_refused(tx_kind kind, const Recipe& base) {
  const PluginInfo* info = require_plugin(kind, base.name);
  ASSERT_NE(info, nullptr);
  for (const auto& def : info->params) {
    for (const auto& value : bad_values(def)) {
      Recipe r = base;
      r.overrides.push_back(def.name + "=" + value);
      try {
        tx::Object o = create(kind, r);
        ADD_FAILURE() << base.name << ": accepted " << def.name << ": " << value << " (a "
                      << tx::param_type_name(def.type) << " parameter"
                      << (def.has_min ? ", min " + yaml_number(def.min) : "")
                      << (def.has_max ? ", max " + yaml_number(def.max) : "")
                      << (def.choices.empty() ? "" : ", one of " + def.choices) << ")";
      } catch (const tx::Error& e) {
        EXPECT_TRUE(contains(e.what(), def.name))
            << base.name << ": the refusal of " << def.name << ": " << value
            << " does not name the key: " << e.what();
      }
    }
  }
}

// Every parameter is documented.
inline void check_documented(tx_kind kind, const std::string& name) {
  const PluginInfo* info = require_plugin(kind, name);
  ASSERT_NE(info, nullptr);
  EXPECT_FALSE(info->version.empty()) << name << ": no version";
  EXPECT_FALSE(info->description.empty()) << name << ": no description";
  for (const auto& d : info->params) {
    EXPECT_FALSE(d.name.empty()) << name << ": a parameter without a name";
    EXPECT_FALSE(d.description.empty()) << name << ": parameter '" << d.name << "' is undocumented";
    if (d.has_min && d.has_max) {
      EXPECT_LE(d.min, d.max) << name << "." << d.name;
    }
  }
}

// Runs `body(thread_index)` on kThreads threads at once and joins them.
template <class Body>
void run_concurrently(Body body) {
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int t = 0; t < kThreads; ++t) threads.emplace_back([&body, t] { body(t); });
  for (auto& th : threads) th.join();
}

// Expects `f` to throw a tx::Error with `status` (unless TX_OK is given,
// meaning any status) whose message contains `word`.
template <class F>
void expect_refused(F&& f, tx_status status, const std::string& word, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << what << ": was accepted";
  } catch (const tx::Error& e) {
    if (status != TX_OK) {
      EXPECT_EQ(e.status(), status) << what << ": " << e.what();
    }
    EXPECT_TRUE(contains(e.what(), word))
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

  static EnvHandle make(const std::string& name, const std::string& yaml, uint64_t seed = 1) {
    EnvHandle h;
    Recipe r;
    r.name = name;
    r.params_yaml = yaml;
    r.seed = seed;
    h.object = create(TX_KIND_ENV, r);
    tx::EnvRef e(h.object);
    h.spec_c = e.spec_c();
    h.spec = e.spec();
    return h;
  }
};

// Random-action experience with a k-action history (most recent first,
// padded with action 0 at the start of an episode), resetting when an
// episode ends.
inline std::vector<tx::Experience> collect_experiences(const EnvHandle& env, uint32_t k,
                                                       uint32_t steps, uint64_t seed) {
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

}  // namespace conformance
}  // namespace texplore
