// libFuzzer target: the SDK's parameter parser over arbitrary trees, as a
// plugin sees them through the host's tx_params_api. The text becomes a tree;
// at every node (up to a bound) run tx::validate_params against schemas of
// every parameter type, width, range and choice, every tx::Params getter,
// tx::parse_plugin_choice, and the scalar parsers of
// texplore/sdk/params.hpp on every scalar, also as a schema default (the
// YAML text a plugin declares). tx::Error is the only answer allowed; and
// when validate_params accepts a map, every getter of that schema must too
// (the host validates before create, the plugin reads after).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "texplore/core/param_tree.hpp"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/params.hpp"
#include "texplore/sdk/plugin_choice.hpp"

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_params: %s\n", what.c_str());
  std::abort();
}

namespace param = tx::param;

std::vector<tx::ParamDef> typed_schema() {
  return {
      param::integer("n", "3", "an int64"),
      param::uint32("u", "7", "a uint32"),
      param::int32("i", "-2", "an int32").range(-100, 100),
      param::uint64("w", "1", "a uint64"),
      param::real("x", "0.5", "a real").range(0, 1),
      param::real("y", "-1e300", "an unbounded real"),
      param::boolean("flag", "false", "a bool"),
      param::string("mode", "a", "a choice").one_of("a|b|c"),
      param::string("label", "", "any string"),
      param::int_list("ints", "[1, 2]", "ints").range(-5, 5),
      param::real_list("reals", "[]", "reals"),
      param::string_list("names", "[a, b]", "strings"),
      param::node("learner", "m5_tree", "a plugin choice"),
  };
}

std::vector<tx::ParamDef> required_schema() {
  return {param::integer("n", nullptr, "required int"), param::real("x", nullptr, "required real"),
          param::string("name", nullptr, "required string")};
}

// Reads every parameter of `schema` from `map` the way a plugin does.
void read_all(const tx::Params& p, const std::vector<tx::ParamDef>& schema) {
  for (const auto& d : schema) {
    switch (d.type) {
      case TX_PARAM_INT:
        switch (d.width) {
          case tx::IntWidth::int64: p.get<int64_t>(d.name); break;
          case tx::IntWidth::int32: p.get<int32_t>(d.name); break;
          case tx::IntWidth::uint32: p.get<uint32_t>(d.name); break;
          case tx::IntWidth::uint64: p.get<uint64_t>(d.name); break;
        }
        break;
      case TX_PARAM_REAL: p.get_real(d.name); break;
      case TX_PARAM_BOOL: p.get_bool(d.name); break;
      case TX_PARAM_STRING: p.get_string(d.name); break;
      case TX_PARAM_INT_LIST: p.get_int_list(d.name); break;
      case TX_PARAM_REAL_LIST: p.get_real_list(d.name); break;
      case TX_PARAM_STRING_LIST: p.get_string_list(d.name); break;
      case TX_PARAM_NODE:
        if (const tx_param_node* n = p.node(d.name)) tx::parse_plugin_choice(p.api(), n);
        break;
    }
    p.path_of(d.name);
    p.where(d.name);
  }
}

void check_schema(const tx_params_api* api, const tx_param_node* node, const std::vector<tx::ParamDef>& schema) {
  try {
    tx::validate_params(api, node, schema, "fuzzed");
  } catch (const tx::Error&) {
    return;
  }
  const tx::Params p(api, node, &schema);
  try {
    read_all(p, schema);
  } catch (const tx::ParameterError& e) {
    // A nested plugin choice is the plugin's to check, not validate_params'.
    const std::string learner = std::string(api->path(node)).empty() ? "learner"
                                                                     : std::string(api->path(node)) + ".learner";
    if (std::string(e.what()).find(learner) == std::string::npos)
      finding(std::string("validate_params accepted what a getter refuses: ") + e.what());
  } catch (const tx::Error& e) {
    finding(std::string("a getter of a validated map failed: ") + e.what());
  }
}

void scalar_parsers(const std::string& text) {
  long long i = 0;
  double r = 0;
  bool b = false;
  tx::parse::integer(text, i);
  if (tx::parse::real(text, r)) tx::number_text(r);
  tx::parse::boolean(text, b);
  tx::parse::flow_list(text);
  // The same text as a plugin's declared default.
  std::vector<tx::ParamDef> defaults = {
      param::integer("i", text.c_str(), ""),     param::real("r", text.c_str(), ""),
      param::boolean("b", text.c_str(), ""),     param::string("s", text.c_str(), "").one_of("x|y"),
      param::int_list("il", text.c_str(), ""),   param::real_list("rl", text.c_str(), ""),
      param::string_list("sl", text.c_str(), ""),
  };
  const tx::Params p(texplore::params_api(), nullptr, &defaults);
  for (const auto& d : defaults) {
    try {
      read_all(p, {d});
    } catch (const tx::Error&) {
    }
  }
}

// Nodes visited per input: a tree may hold 200000.
constexpr size_t kMaxVisits = 512;

void visit(const tx_params_api* api, const texplore::ParamNode& node, size_t& visits) {
  if (++visits > kMaxVisits) return;
  const tx_param_node* c = node.c();
  try {
    tx::parse_plugin_choice(api, c);
  } catch (const tx::Error&) {
  }
  check_schema(api, c, typed_schema());
  check_schema(api, c, required_schema());
  if (node.type == TX_NODE_SCALAR) scalar_parsers(node.scalar);
  for (size_t i = 0; i < api->size(c); ++i) {
    api->at(c, i);
    api->key_at(c, i);
    api->key_location(c, i);
  }
  api->get(c, "name");
  for (const auto& item : node.items) visit(api, *item, visits);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::shared_ptr<const texplore::ParamNode> root;
  try {
    root = texplore::parse_param_text(text, "fuzz.yaml");
  } catch (const tx::Error&) {
    scalar_parsers(text.substr(0, 256));
    return 0;
  }
  size_t visits = 0;
  visit(texplore::params_api(), *root, visits);
  // Overrides on the tree, each scalar of the top map as "key=value" text.
  if (root->type == TX_NODE_MAP || root->type == TX_NODE_NULL) {
    std::vector<std::string> overrides;
    for (size_t i = 0; i < root->items.size() && overrides.size() < 8; ++i)
      if (root->items[i]->type == TX_NODE_SCALAR) overrides.push_back(root->items[i]->scalar);
    try {
      texplore::apply_overrides(root, overrides, "--set");
    } catch (const tx::Error&) {
    }
  }
  return 0;
}
