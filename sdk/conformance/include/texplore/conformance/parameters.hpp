// Checks of every kind about parameters and documentation: unknown keys and
// values the schema rules out are refused naming the key, and the plugin and
// each parameter are documented.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {

// Values of a parameter that its schema must refuse.
inline std::vector<std::string> bad_values(const tx::ParamDef& d) {
  std::vector<std::string> v;
  switch (d.type) {
    case TX_PARAM_INT:
    case TX_PARAM_REAL: {
      v.push_back("definitely_not_a_number");
      const bool is_int = d.type == TX_PARAM_INT;
      if (d.has_min && std::isfinite(d.min))
        v.push_back(yaml_number(is_int ? std::floor(d.min) - 1 : d.min - std::max(1.0, std::fabs(d.min))));
      if (d.has_max && std::isfinite(d.max))
        v.push_back(yaml_number(is_int ? std::ceil(d.max) + 1 : d.max + std::max(1.0, std::fabs(d.max))));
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
inline void check_unknown_key_refused(Report& report, tx_kind kind, const Recipe& base) {
  require_plugin(report, kind, base.name);
  Recipe r = base;
  r.overrides.push_back(std::string(kUnknownKey) + "=1");
  try {
    tx::Object o = create(kind, r);
    TEXPLORE_FAIL(report) << base.name << ": accepted the unknown parameter '" << kUnknownKey << "'";
  } catch (const tx::Error& e) {
    TEXPLORE_EXPECT(report, contains(e.what(), kUnknownKey))
        << base.name << ": the refusal of an unknown key does not name it: " << e.what();
    TEXPLORE_EXPECT_CMP(report, e.status(), ==, TX_ERR_PARAMETER) << e.what();
    TEXPLORE_EXPECT(report, !contains(e.what(), "\n")) << "not a one-line message: " << e.what();
  }
}

// Every value the schema rules out (wrong type, out of range, not one of the
// choices) is refused with a message naming the key.
inline void check_bad_values_refused(Report& report, tx_kind kind, const Recipe& base) {
  const PluginInfo& info = require_plugin(report, kind, base.name);
  for (const auto& def : info.params) {
    for (const auto& value : bad_values(def)) {
      Recipe r = base;
      r.overrides.push_back(def.name + "=" + value);
      try {
        tx::Object o = create(kind, r);
        TEXPLORE_FAIL(report) << base.name << ": accepted " << def.name << ": " << value << " (a "
                              << tx::param_type_name(def.type) << " parameter"
                              << (def.has_min ? ", min " + yaml_number(def.min) : "")
                              << (def.has_max ? ", max " + yaml_number(def.max) : "")
                              << (def.choices.empty() ? "" : ", one of " + def.choices) << ")";
      } catch (const tx::Error& e) {
        TEXPLORE_EXPECT(report, contains(e.what(), def.name))
            << base.name << ": the refusal of " << def.name << ": " << value << " does not name the key: " << e.what();
      }
    }
  }
}

// The plugin, its version and every parameter are documented.
inline void check_documented(Report& report, tx_kind kind, const std::string& name) {
  const PluginInfo& info = require_plugin(report, kind, name);
  TEXPLORE_EXPECT(report, !info.version.empty()) << name << ": no version";
  TEXPLORE_EXPECT(report, !info.description.empty()) << name << ": no description";
  for (const auto& d : info.params) {
    TEXPLORE_EXPECT(report, !d.name.empty()) << name << ": a parameter without a name";
    TEXPLORE_EXPECT(report, !d.description.empty()) << name << ": parameter '" << d.name << "' is undocumented";
    if (d.has_min && d.has_max) {
      TEXPLORE_EXPECT_CMP(report, d.min, <=, d.max) << name << "." << d.name;
    }
  }
}

// The three checks above for a Subject of `kind` (its context comes from
// the subject's environment where the kind needs one).
inline Recipe parameter_recipe(Report& report, tx_kind kind, const Subject& s, EnvHandle& env) {
  if (kind != TX_KIND_ENV && kind != TX_KIND_LEARNER) env = make_env(report, s.env, s.env_params, 3);
  return subject_recipe(kind, s, env.spec_c ? &env : nullptr);
}

template <tx_kind Kind>
void unknown_parameter_refused(Report& report, const Subject& s) {
  EnvHandle env;
  check_unknown_key_refused(report, Kind, parameter_recipe(report, Kind, s, env));
}

template <tx_kind Kind>
void bad_parameter_values_refused(Report& report, const Subject& s) {
  EnvHandle env;
  check_bad_values_refused(report, Kind, parameter_recipe(report, Kind, s, env));
}

template <tx_kind Kind>
void documented(Report& report, const Subject& s) {
  check_documented(report, Kind, s.name);
}

}  // namespace conformance
}  // namespace texplore
