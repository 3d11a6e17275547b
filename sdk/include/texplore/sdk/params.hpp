// Parameter schemas (what `texplore describe` prints and what the host
// validates before create) and a typed reader over the host's read-only YAML
// view. Defaults live only in the schema, so the documentation, the resolved
// configuration and the plugin's behaviour cannot drift apart.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <type_traits>

#include "texplore/abi.h"
#include "texplore/sdk/error.hpp"

namespace tx {

// The C++ integer type an integer parameter is read as. The schema states it
// (param::uint32, ...), the host refuses values that do not fit it before
// create, and Params reads the parameter only as that type, so a plugin can
// never silently narrow a value the schema let through.
enum class IntWidth { int64, int32, uint32, uint64 };

inline const char* int_width_name(IntWidth w) {
  switch (w) {
    case IntWidth::int64: return "64-bit integer";
    case IntWidth::int32: return "32-bit integer";
    case IntWidth::uint32: return "32-bit unsigned integer";
    case IntWidth::uint64: return "64-bit unsigned integer";
  }
  return "integer";
}

template <class Int>
constexpr IntWidth int_width_of() {
  static_assert(std::is_integral_v<Int> && sizeof(Int) >= 4,
                "integer parameters are read as int32_t, uint32_t, int64_t or uint64_t");
  if constexpr (std::is_signed_v<Int>) return sizeof(Int) == 4 ? IntWidth::int32 : IntWidth::int64;
  else return sizeof(Int) == 4 ? IntWidth::uint32 : IntWidth::uint64;
}

// One documented parameter. Build with the helpers below, e.g.
//   tx::param::real("lambda", "0.05", "λ of the λ-returns (Alg. A.2)").range(0, 1)
struct ParamDef {
  std::string name;
  tx_param_type type = TX_PARAM_STRING;
  bool required = false;
  std::string default_value;  // YAML text; ignored when required
  std::string description;
  bool has_min = false, has_max = false;
  double min = 0, max = 0;
  std::string choices;  // "a|b|c" for strings
  IntWidth width = IntWidth::int64;  // for TX_PARAM_INT and TX_PARAM_INT_LIST

  ParamDef& range(double lo, double hi) {
    has_min = has_max = true;
    min = lo;
    max = hi;
    return *this;
  }
  ParamDef& at_least(double lo) {
    has_min = true;
    min = lo;
    return *this;
  }
  ParamDef& at_most(double hi) {
    has_max = true;
    max = hi;
    return *this;
  }
  // Empty when the declared range fits the declared width; else why not.
  std::string width_problem() const {
    if (type != TX_PARAM_INT && type != TX_PARAM_INT_LIST) return "";
    if (width == IntWidth::int64) return "";  // what the parser reads anyway
    double lo = -9223372036854775808.0, hi = 9223372036854774784.0;
    if (width == IntWidth::int32) lo = -2147483648.0, hi = 2147483647.0;
    if (width == IntWidth::uint32) lo = 0, hi = 4294967295.0;
    if (width == IntWidth::uint64) lo = 0;
    if (!has_min || !has_max || min < lo || max > hi)
      return "parameter '" + name + "' is read as a " + int_width_name(width) +
             " but its range does not fit one (declare it with param::integer_of<T> or narrow range())";
    return "";
  }
  ParamDef& one_of(const std::string& options) {
    choices = options;
    return *this;
  }
};

namespace param {
inline ParamDef make(tx_param_type t, const char* name, const char* def,
                     const char* desc) {
  ParamDef p;
  p.name = name;
  p.type = t;
  p.required = def == nullptr;
  p.default_value = def ? def : "";
  p.description = desc;
  return p;
}
inline ParamDef integer(const char* n, const char* d, const char* desc) {
  return make(TX_PARAM_INT, n, d, desc);
}
// Integers of a declared width: the range is the type's unless narrowed with
// range()/at_least()/at_most(); read them with Params::get<uint32_t>(...) etc.
template <class Int>
ParamDef integer_of(const char* n, const char* d, const char* desc) {
  ParamDef p = make(TX_PARAM_INT, n, d, desc);
  p.width = int_width_of<Int>();
  p.has_min = p.has_max = true;
  p.min = static_cast<double>(std::numeric_limits<Int>::min());
  // uint64/int64 maxima are not doubles; 2^63 - 1024 is, and fits both.
  p.max = sizeof(Int) == 8 ? 9223372036854774784.0 : static_cast<double>(std::numeric_limits<Int>::max());
  return p;
}
inline ParamDef uint32(const char* n, const char* d, const char* desc) {
  return integer_of<uint32_t>(n, d, desc);
}
inline ParamDef int32(const char* n, const char* d, const char* desc) {
  return integer_of<int32_t>(n, d, desc);
}
inline ParamDef uint64(const char* n, const char* d, const char* desc) {
  return integer_of<uint64_t>(n, d, desc);
}
inline ParamDef real(const char* n, const char* d, const char* desc) {
  return make(TX_PARAM_REAL, n, d, desc);
}
inline ParamDef boolean(const char* n, const char* d, const char* desc) {
  return make(TX_PARAM_BOOL, n, d, desc);
}
inline ParamDef string(const char* n, const char* d, const char* desc) {
  return make(TX_PARAM_STRING, n, d, desc);
}
inline ParamDef int_list(const char* n, const char* d, const char* desc) {
  return make(TX_PARAM_INT_LIST, n, d, desc);
}
inline ParamDef real_list(const char* n, const char* d, const char* desc) {
  return make(TX_PARAM_REAL_LIST, n, d, desc);
}
inline ParamDef string_list(const char* n, const char* d, const char* desc) {
  return make(TX_PARAM_STRING_LIST, n, d, desc);
}
// Any YAML subtree (e.g. a nested plugin choice); the plugin checks it.
inline ParamDef node(const char* n, const char* d, const char* desc) {
  return make(TX_PARAM_NODE, n, d, desc);
}
}  // namespace param

inline const char* param_type_name(uint32_t t) {
  switch (t) {
    case TX_PARAM_INT: return "int";
    case TX_PARAM_REAL: return "real";
    case TX_PARAM_BOOL: return "bool";
    case TX_PARAM_STRING: return "string";
    case TX_PARAM_INT_LIST: return "list of int";
    case TX_PARAM_REAL_LIST: return "list of real";
    case TX_PARAM_STRING_LIST: return "list of string";
    case TX_PARAM_NODE: return "yaml";
  }
  return "?";
}

// Scalar parsing shared by the SDK and the host, so both accept the same text.
namespace parse {
inline bool integer(const std::string& text, long long& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && end && *end == '\0';
}
inline bool real(const std::string& text, double& out) {
  if (text.empty()) return false;
  if (text == ".inf" || text == "inf") { out = HUGE_VAL; return true; }
  if (text == "-.inf" || text == "-inf") { out = -HUGE_VAL; return true; }
  errno = 0;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end && *end == '\0' && std::isfinite(out);
}
inline bool boolean(const std::string& text, bool& out) {
  if (text == "true" || text == "True" || text == "yes" || text == "on") {
    out = true;
    return true;
  }
  if (text == "false" || text == "False" || text == "no" || text == "off") {
    out = false;
    return true;
  }
  return false;
}
// Items of a flow list written as a default, e.g. "[1, 2, 3]" or "[]".
inline std::vector<std::string> flow_list(const std::string& text) {
  std::vector<std::string> items;
  std::string body = text;
  if (!body.empty() && body.front() == '[') body.erase(0, 1);
  if (!body.empty() && body.back() == ']') body.pop_back();
  std::stringstream ss(body);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos) continue;
    items.push_back(item.substr(b, e - b + 1));
  }
  return items;
}
}  // namespace parse

// A bound or value as a user wrote it: whole numbers in full, others to 10
// significant digits.
inline std::string number_text(double v) {
  char buf[64];
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9.2e18)
    std::snprintf(buf, sizeof(buf), "%lld", static_cast<long long>(v));
  else
    std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

// Typed, schema-aware reader over a tx_param_node map.
class Params {
 public:
  Params() = default;
  Params(const tx_params_api* api, const tx_param_node* node,
         const std::vector<ParamDef>* schema)
      : api_(api), node_(node), schema_(schema) {}

  // True when the YAML gave the key explicitly. A resolved configuration
  // (config.resolved.yaml, which trials and --resume run from) writes every
  // default out, so decide nothing by has() that a default written out would
  // change: compare values instead.
  bool has(const std::string& key) const { return raw(key) != nullptr; }

  long long get_int(const std::string& key) const {
    long long v = 0;
    const std::string text = scalar_text(key);
    if (!parse::integer(text, v)) fail(key, "expected an integer, got '" + text + "'");
    check_range(key, static_cast<double>(v));
    check_fits(key, v);
    return v;
  }
  // An integer parameter as the type its schema declares (param::uint32 is
  // read as get<uint32_t>); any other type is a plugin bug and refused.
  template <class Int>
  Int get(const std::string& key) const {
    const ParamDef& d = def_or_throw(key);
    if (d.type != TX_PARAM_INT || d.width != int_width_of<Int>())
      throw Error(TX_ERR_INTERNAL, "plugin bug: parameter '" + key + "' is declared as a " +
                                       (d.type == TX_PARAM_INT ? int_width_name(d.width) : param_type_name(d.type)) +
                                       " but read as a " + int_width_name(int_width_of<Int>()));
    return static_cast<Int>(get_int(key));
  }
  double get_real(const std::string& key) const {
    double v = 0;
    const std::string text = scalar_text(key);
    if (!parse::real(text, v)) fail(key, "expected a number, got '" + text + "'");
    check_range(key, v);
    return v;
  }
  bool get_bool(const std::string& key) const {
    bool v = false;
    const std::string text = scalar_text(key);
    if (!parse::boolean(text, v)) fail(key, "expected true or false, got '" + text + "'");
    return v;
  }
  std::string get_string(const std::string& key) const {
    const std::string text = scalar_text(key);
    const ParamDef* def = find(key);
    if (def && !def->choices.empty() && !in_choices(def->choices, text))
      fail(key, "expected one of " + def->choices + ", got '" + text + "'");
    return text;
  }
  std::vector<long long> get_int_list(const std::string& key) const {
    std::vector<long long> out;
    for (const auto& item : list_text(key)) {
      long long v = 0;
      if (!parse::integer(item, v)) fail(key, "expected a list of integers, got item '" + item + "'");
      check_range(key, static_cast<double>(v));
      out.push_back(v);
    }
    return out;
  }
  std::vector<double> get_real_list(const std::string& key) const {
    std::vector<double> out;
    for (const auto& item : list_text(key)) {
      double v = 0;
      if (!parse::real(item, v)) fail(key, "expected a list of numbers, got item '" + item + "'");
      check_range(key, v);
      out.push_back(v);
    }
    return out;
  }
  std::vector<std::string> get_string_list(const std::string& key) const {
    return list_text(key);
  }
  // The raw subtree (NULL when absent); for TX_PARAM_NODE parameters.
  const tx_param_node* node(const std::string& key) const { return raw(key); }
  const tx_param_node* root() const { return node_; }
  const tx_params_api* api() const { return api_; }

  // The dotted YAML path of `key` (also when the YAML left it out).
  std::string path_of(const std::string& key) const {
    const tx_param_node* n = raw(key);
    if (api_ && n) return api_->path(n);
    const std::string base = api_ && node_ ? api_->path(node_) : "";
    return base.empty() ? key : base + "." + key;
  }

  // "file:line:col: path.key" for messages about `key`.
  std::string where(const std::string& key) const {
    const tx_param_node* n = raw(key);
    std::string loc, path;
    if (api_ && n) {
      loc = api_->location(n);
      path = api_->path(n);
    } else if (api_ && node_) {
      loc = api_->location(node_);
      path = api_->path(node_);
      path = path.empty() ? key : path + "." + key;
    } else {
      path = key;
    }
    return loc.empty() ? path : loc + ": " + path;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw ParameterError(where(key) + ": " + why);
  }

 private:
  const tx_param_node* raw(const std::string& key) const {
    if (!api_ || !node_) return nullptr;
    return api_->get(node_, key.c_str());
  }
  const ParamDef* find(const std::string& key) const {
    if (!schema_) return nullptr;
    for (const auto& d : *schema_)
      if (d.name == key) return &d;
    return nullptr;
  }
  const ParamDef& def_or_throw(const std::string& key) const {
    const ParamDef* d = find(key);
    if (!d) throw Error(TX_ERR_INTERNAL, "plugin bug: parameter '" + key + "' is read but not in its schema");
    return *d;
  }
  std::string scalar_text(const std::string& key) const {
    const tx_param_node* n = raw(key);
    if (n) {
      if (api_->type(n) != TX_NODE_SCALAR) fail(key, "expected a scalar value");
      return api_->scalar(n);
    }
    const ParamDef& d = def_or_throw(key);
    if (d.required) fail(key, "missing required parameter");
    return d.default_value;
  }
  std::vector<std::string> list_text(const std::string& key) const {
    const tx_param_node* n = raw(key);
    std::vector<std::string> out;
    if (n) {
      if (api_->type(n) == TX_NODE_SCALAR) {  // a single value is a list of one
        out.emplace_back(api_->scalar(n));
        return out;
      }
      if (api_->type(n) != TX_NODE_LIST) fail(key, "expected a list");
      for (size_t i = 0; i < api_->size(n); ++i) {
        const tx_param_node* item = api_->at(n, i);
        if (api_->type(item) != TX_NODE_SCALAR) fail(key, "expected a list of scalars");
        out.emplace_back(api_->scalar(item));
      }
      return out;
    }
    const ParamDef& d = def_or_throw(key);
    if (d.required) fail(key, "missing required parameter");
    return parse::flow_list(d.default_value);
  }
  // Values the host let through are within the range; an SDK reading a
  // 1.0 schema (no width) still never hands out a value its width cannot hold.
  void check_fits(const std::string& key, long long v) const {
    const ParamDef* d = find(key);
    if (!d) return;
    bool fits = true;
    if (d->width == IntWidth::int32) fits = v >= INT32_MIN && v <= INT32_MAX;
    if (d->width == IntWidth::uint32) fits = v >= 0 && v <= static_cast<long long>(UINT32_MAX);
    if (d->width == IntWidth::uint64) fits = v >= 0;
    if (!fits) fail(key, "value " + std::to_string(v) + " does not fit a " + int_width_name(d->width));
  }
  void check_range(const std::string& key, double v) const {
    const ParamDef* d = find(key);
    if (!d) return;
    if (d->has_min && v < d->min) fail(key, "value " + number_text(v) + " is below the minimum " + number_text(d->min));
    if (d->has_max && v > d->max) fail(key, "value " + number_text(v) + " is above the maximum " + number_text(d->max));
  }
  static bool in_choices(const std::string& choices, const std::string& v) {
    std::stringstream ss(choices);
    std::string c;
    while (std::getline(ss, c, '|'))
      if (c == v) return true;
    return false;
  }

  const tx_params_api* api_ = nullptr;
  const tx_param_node* node_ = nullptr;
  const std::vector<ParamDef>* schema_ = nullptr;
};

// Validates a parameter map against a schema: unknown keys, types, ranges,
// choices, required keys. The host calls this before create(); plugins get the
// same checks again through Params. Throws ParameterError naming the key.
inline void validate_params(const tx_params_api* api, const tx_param_node* map,
                            const std::vector<ParamDef>& schema,
                            const std::string& plugin_name) {
  Params reader(api, map, &schema);
  if (api && map) {
    const tx_node_type t = api->type(map);
    if (t != TX_NODE_MAP && t != TX_NODE_NULL)
      throw ParameterError(std::string(api->location(map)) + ": " + api->path(map) +
                           ": parameters of '" + plugin_name + "' must be a map");
    for (size_t i = 0; t == TX_NODE_MAP && i < api->size(map); ++i) {
      const std::string key = api->key_at(map, i);
      bool known = false;
      for (const auto& d : schema) known = known || d.name == key;
      if (!known) {
        std::string names;
        for (const auto& d : schema) names += (names.empty() ? "" : ", ") + d.name;
        const std::string why = "unknown parameter of '" + plugin_name + "' (known: " +
                                (names.empty() ? "none" : names) + ")";
        if (TX_HAS_FIELD(api, tx_params_api, key_location) && api->key_location) {
          const std::string path = api->path(map);
          throw ParameterError(std::string(api->key_location(map, i)) + ": " +
                               (path.empty() ? key : path + "." + key) + ": " + why);
        }
        reader.fail(key, why);
      }
    }
  }
  for (const auto& d : schema) {
    if (d.required && !reader.has(d.name)) reader.fail(d.name, "missing required parameter of '" + plugin_name + "'");
    switch (d.type) {
      case TX_PARAM_INT: reader.get_int(d.name); break;
      case TX_PARAM_REAL: reader.get_real(d.name); break;
      case TX_PARAM_BOOL: reader.get_bool(d.name); break;
      case TX_PARAM_STRING: reader.get_string(d.name); break;
      case TX_PARAM_INT_LIST: reader.get_int_list(d.name); break;
      case TX_PARAM_REAL_LIST: reader.get_real_list(d.name); break;
      case TX_PARAM_STRING_LIST: reader.get_string_list(d.name); break;
      case TX_PARAM_NODE: break;
    }
  }
}

}  // namespace tx
