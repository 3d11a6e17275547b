// Checks of every kind about what the ABI itself asks of a plugin's factory
// and vtable (abi.h): the vtable is at least as large as its kind's ABI 1.0
// vtable and offers every required function; get_extension answers an
// unknown or NULL id with NULL; the features the factory declares match the
// optional functions the vtable offers; the factory has a reverse-DNS id.
//
// The host refuses a short vtable or a NULL required function when it loads
// a library, so VtableWellFormed fails only for an object whose vtable
// differs from its factory's; it is here so that `texplore conform` states
// it for every plugin.
#pragma once

#include <cctype>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {

#define TEXPLORE_CONFORMANCE_END_OF_(type, field) (offsetof(type, field) + sizeof(type::field))
#define TEXPLORE_CONFORMANCE_FN_(type, fn) {#fn, offsetof(type, fn)}

// What abi.h fixes about a kind's vtable.
struct VtableLayout {
  size_t abi10_size = 0;     // every member ABI 1.0 has
  size_t extension_end = 0;  // the end of get_extension (ABI 1.1)
  std::vector<std::pair<const char*, size_t>> required;  // name, offset
};

inline const VtableLayout& vtable_layout(tx_kind kind) {
  static const VtableLayout env{
      TEXPLORE_CONFORMANCE_END_OF_(tx_env_vtable, realtime_stop),
      TEXPLORE_CONFORMANCE_END_OF_(tx_env_vtable, get_extension),
      {TEXPLORE_CONFORMANCE_FN_(tx_env_vtable, destroy), TEXPLORE_CONFORMANCE_FN_(tx_env_vtable, copy),
       TEXPLORE_CONFORMANCE_FN_(tx_env_vtable, spec), TEXPLORE_CONFORMANCE_FN_(tx_env_vtable, reset),
       TEXPLORE_CONFORMANCE_FN_(tx_env_vtable, step), TEXPLORE_CONFORMANCE_FN_(tx_env_vtable, seed_experiences)}};
  static const VtableLayout learner{
      TEXPLORE_CONFORMANCE_END_OF_(tx_learner_vtable, predict_member),
      TEXPLORE_CONFORMANCE_END_OF_(tx_learner_vtable, get_extension),
      {TEXPLORE_CONFORMANCE_FN_(tx_learner_vtable, destroy), TEXPLORE_CONFORMANCE_FN_(tx_learner_vtable, copy),
       TEXPLORE_CONFORMANCE_FN_(tx_learner_vtable, update), TEXPLORE_CONFORMANCE_FN_(tx_learner_vtable, predict),
       TEXPLORE_CONFORMANCE_FN_(tx_learner_vtable, sample)}};
  static const VtableLayout model{
      TEXPLORE_CONFORMANCE_END_OF_(tx_model_vtable, distribution),
      TEXPLORE_CONFORMANCE_END_OF_(tx_model_vtable, get_extension),
      {TEXPLORE_CONFORMANCE_FN_(tx_model_vtable, destroy), TEXPLORE_CONFORMANCE_FN_(tx_model_vtable, copy),
       TEXPLORE_CONFORMANCE_FN_(tx_model_vtable, update), TEXPLORE_CONFORMANCE_FN_(tx_model_vtable, sample),
       TEXPLORE_CONFORMANCE_FN_(tx_model_vtable, stats)}};
  static const VtableLayout planner{
      TEXPLORE_CONFORMANCE_END_OF_(tx_planner_vtable, model_changed),
      TEXPLORE_CONFORMANCE_END_OF_(tx_planner_vtable, get_extension),
      {TEXPLORE_CONFORMANCE_FN_(tx_planner_vtable, destroy), TEXPLORE_CONFORMANCE_FN_(tx_planner_vtable, copy),
       TEXPLORE_CONFORMANCE_FN_(tx_planner_vtable, plan), TEXPLORE_CONFORMANCE_FN_(tx_planner_vtable, action_values)}};
  static const VtableLayout explorer{
      TEXPLORE_CONFORMANCE_END_OF_(tx_explorer_vtable, episode_end),
      TEXPLORE_CONFORMANCE_END_OF_(tx_explorer_vtable, get_extension),
      {TEXPLORE_CONFORMANCE_FN_(tx_explorer_vtable, destroy), TEXPLORE_CONFORMANCE_FN_(tx_explorer_vtable, copy),
       TEXPLORE_CONFORMANCE_FN_(tx_explorer_vtable, choose)}};
  switch (kind) {
    case TX_KIND_ENV: return env;
    case TX_KIND_LEARNER: return learner;
    case TX_KIND_MODEL: return model;
    case TX_KIND_PLANNER: return planner;
    case TX_KIND_EXPLORER: return explorer;
  }
  return env;
}

#undef TEXPLORE_CONFORMANCE_FN_
#undef TEXPLORE_CONFORMANCE_END_OF_

inline uint32_t vtable_size(const void* vtable) { return *static_cast<const uint32_t*>(vtable); }

// The loaded plugin's factory, as the host holds it (ends the check when the
// host cannot tell).
inline const tx_factory& require_factory(Report& report, const std::string& name) {
  const tx_host* host = runtime().host();
  const auto* ext = static_cast<const tx_host_plugins_ext*>(tx::Host(host).extension(TX_HOST_EXT_PLUGINS));
  TEXPLORE_REQUIRE(report, ext && TX_VT_HAS(ext, tx_host_plugins_ext, find))
      << "the host offers no " << TX_HOST_EXT_PLUGINS << " extension to read factories with";
  const tx_factory* f = ext->find(host->host_data, name.c_str());
  TEXPLORE_REQUIRE(report, f != nullptr) << "the host has no factory named '" << name << "'";
  return *f;
}

// Reports every way `vtable` falls short of its kind's ABI 1.0 vtable.
inline void check_vtable(Report& report, tx_kind kind, const void* vtable, const std::string& whose) {
  TEXPLORE_REQUIRE(report, vtable != nullptr) << whose << " is NULL";
  const VtableLayout& layout = vtable_layout(kind);
  const uint32_t size = vtable_size(vtable);
  TEXPLORE_REQUIRE(report, size >= layout.abi10_size)
      << whose << " is " << size << " bytes (struct_size), ABI 1.0 needs at least " << layout.abi10_size
      << " for a " << kind_name(kind);
  for (const auto& [fn, offset] : layout.required) {
    const void* const* slot = reinterpret_cast<const void* const*>(static_cast<const char*>(vtable) + offset);
    TEXPLORE_EXPECT(report, *slot != nullptr) << whose << " lacks the required function '" << fn << "' (NULL)";
  }
}

template <tx_kind Kind>
void vtable_well_formed(Report& report, const Subject& s) {
  const tx_factory& factory = require_factory(report, s.name);
  check_vtable(report, Kind, factory.vtable, "the factory's vtable");
  const Instance in = make_instance(report, Kind, s);
  const tx_object* o = in.object.c();
  TEXPLORE_EXPECT_CMP(report, o->kind, ==, static_cast<uint32_t>(Kind)) << "the created object's kind";
  if (o->vtable != factory.vtable) check_vtable(report, Kind, o->vtable, "the created object's vtable");
}

constexpr const char* kUnknownExtension = "org.texplore.conformance.definitely_not_an_extension";

template <tx_kind Kind>
void unknown_extension_is_null(Report& report, const Subject& s) {
  const Instance in = make_instance(report, Kind, s);
  const tx_object* o = in.object.c();
  const uint32_t size = vtable_size(o->vtable);
  if (size < vtable_layout(Kind).extension_end) {
    TEXPLORE_NOTE(report) << "an ABI 1.0 vtable (" << size << " bytes): no extensions";
    return;
  }
  const tx_get_extension_fn get = tx::vtable_get_extension(Kind, o->vtable);
  if (get == nullptr) {
    TEXPLORE_NOTE(report) << "offers no extensions (get_extension is NULL)";
    return;
  }
  TEXPLORE_EXPECT(report, get(o->instance, kUnknownExtension) == nullptr)
      << "get_extension(\"" << kUnknownExtension << "\") is not NULL: an unknown id must give NULL";
  TEXPLORE_EXPECT(report, get(o->instance, "") == nullptr) << "get_extension(\"\") is not NULL";
  TEXPLORE_EXPECT(report, get(o->instance, nullptr) == nullptr) << "get_extension(NULL) is not NULL";
  // get_extension is [any].
  std::vector<int> answered(static_cast<size_t>(s.workload.threads), 0);
  run_concurrently(s.workload.threads, [&](int t) {
    for (int i = 0; i < 50; ++i) answered[static_cast<size_t>(t)] += get(o->instance, kUnknownExtension) == nullptr;
  });
  for (size_t t = 0; t < answered.size(); ++t)
    TEXPLORE_EXPECT_CMP(report, answered[t], ==, 50) << "thread " << t << ": get_extension of an unknown id";
}

// The kind a texplore-defined feature id belongs to ("" when unknown).
inline std::string feature_kind(const std::string& id) {
  for (const char* kind : {"env", "learner", "model", "planner", "explorer"}) {
    const std::string prefix = std::string("org.texplore.") + kind + ".";
    if (id.rfind(prefix, 0) == 0) return kind;
  }
  return "";
}

inline bool feature_defined(const std::string& id) {
  for (const char* known : {TX_FEATURE_ENV_REALTIME, TX_FEATURE_LEARNER_ENSEMBLE, TX_FEATURE_LEARNER_FEATURE_DROP,
                            TX_FEATURE_MODEL_DISTRIBUTION, TX_FEATURE_EXPLORER_PLANNING_BONUS,
                            TX_FEATURE_EXPLORER_EPISODE_END, TX_FEATURE_PLANNER_PLANNING_REWARD})
    if (id == known) return true;
  return false;
}

// A declared feature and the optional functions that implement it go
// together, both ways.
inline void expect_feature_matches(Report& report, const tx::FactoryView& f, const char* feature, bool offered,
                                   const std::string& functions) {
  if (f.has(feature)) {
    TEXPLORE_EXPECT(report, offered) << "declares " << feature << " but its vtable lacks " << functions;
  } else {
    TEXPLORE_EXPECT(report, !offered) << "offers " << functions << " but does not declare " << feature;
  }
}

template <tx_kind Kind>
void features_match_functions(Report& report, const Subject& s) {
  const tx::FactoryView f = tx::view_factory(&require_factory(report, s.name));
  const PluginInfo& info = require_plugin(report, Kind, s.name);
  if (!f.declares_features) {
    TEXPLORE_NOTE(report) << "an ABI 1.0 factory: declares no features";
    return;
  }
  const std::string kind = kind_name(Kind);
  for (const auto& id : f.features) {
    if (id.rfind("org.texplore.", 0) != 0) continue;  // someone else's: not ours to judge
    if (!feature_defined(id)) {
      TEXPLORE_NOTE(report) << "declares " << id << ", which this host does not know (ignored)";
      continue;
    }
    TEXPLORE_EXPECT(report, feature_kind(id) == kind)
        << "declares " << id << ", a feature of a " << feature_kind(id) << ", not of a " << kind;
  }
  const Instance in = make_instance(report, Kind, s);
  const void* vtable = in.object.c()->vtable;
  if constexpr (Kind == TX_KIND_ENV) {
    const auto* v = static_cast<const tx_env_vtable*>(vtable);
    const int present = TX_VT_HAS(v, tx_env_vtable, realtime_start) + TX_VT_HAS(v, tx_env_vtable, realtime_submit) +
                        TX_VT_HAS(v, tx_env_vtable, realtime_wait);
    TEXPLORE_EXPECT(report, present == 0 || present == 3)
        << "offers only some of realtime_start, realtime_submit and realtime_wait (all or none)";
    expect_feature_matches(report, f, TX_FEATURE_ENV_REALTIME, present == 3,
                           "realtime_start, realtime_submit and realtime_wait");
  } else if constexpr (Kind == TX_KIND_LEARNER) {
    const auto* v = static_cast<const tx_learner_vtable*>(vtable);
    const bool members = TX_VT_HAS(v, tx_learner_vtable, num_members);
    const bool member_predict = TX_VT_HAS(v, tx_learner_vtable, predict_member);
    if (members == member_predict)
      expect_feature_matches(report, f, TX_FEATURE_LEARNER_ENSEMBLE, members, "num_members and predict_member");
    else if (f.has(TX_FEATURE_LEARNER_ENSEMBLE))
      TEXPLORE_FAIL(report) << "declares " << TX_FEATURE_LEARNER_ENSEMBLE << " but its vtable lacks "
                            << (members ? "predict_member" : "num_members");
    if (f.has(TX_FEATURE_LEARNER_FEATURE_DROP)) {
      bool has_param = false;
      for (const auto& d : info.params) has_param = has_param || (d.name == "feature_drop" && d.type == TX_PARAM_REAL);
      TEXPLORE_EXPECT(report, has_param) << "declares " << TX_FEATURE_LEARNER_FEATURE_DROP
                                         << " but has no real parameter 'feature_drop'";
    }
  } else if constexpr (Kind == TX_KIND_MODEL) {
    const auto* v = static_cast<const tx_model_vtable*>(vtable);
    expect_feature_matches(report, f, TX_FEATURE_MODEL_DISTRIBUTION, TX_VT_HAS(v, tx_model_vtable, distribution),
                           "distribution");
  } else if constexpr (Kind == TX_KIND_EXPLORER) {
    const auto* v = static_cast<const tx_explorer_vtable*>(vtable);
    expect_feature_matches(report, f, TX_FEATURE_EXPLORER_PLANNING_BONUS,
                           TX_VT_HAS(v, tx_explorer_vtable, planning_bonus), "planning_bonus");
    expect_feature_matches(report, f, TX_FEATURE_EXPLORER_EPISODE_END, TX_VT_HAS(v, tx_explorer_vtable, episode_end),
                           "episode_end");
  }
}

// Empty when `id` looks like a reverse-DNS name (tld.domain.more...), else why not.
inline std::string reverse_dns_problem(const std::string& id) {
  std::vector<std::string> labels(1);
  for (char c : id) {
    if (c == '.') {
      labels.emplace_back();
      continue;
    }
    const unsigned char u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '_' && c != '-') return std::string("it contains '") + c + "'";
    labels.back() += c;
  }
  if (labels.size() < 3) return "it needs a domain and a name: at least three dot-separated labels";
  for (const auto& l : labels)
    if (l.empty()) return "it has an empty label";
  for (char c : labels.front())
    if (!std::isalpha(static_cast<unsigned char>(c))) return "its first label '" + labels.front() + "' is no top-level domain";
  return "";
}

template <tx_kind Kind>
void has_stable_id(Report& report, const Subject& s) {
  const tx::FactoryView f = tx::view_factory(&require_factory(report, s.name));
  if (f.id.empty()) {
    TEXPLORE_NOTE(report) << "no stable id: give one with tx::Info::with_id or texplore_add_plugin(... ID_PREFIX "
                             "com.example); ABI 1.0 plugins have none";
    return;
  }
  const std::string problem = reverse_dns_problem(f.id);
  TEXPLORE_EXPECT(report, problem.empty())
      << "id '" << f.id << "' is not reverse-DNS-like (e.g. com.example." << kind_name(Kind) << "." << s.name
      << "): " << problem;
}

}  // namespace conformance
}  // namespace texplore
