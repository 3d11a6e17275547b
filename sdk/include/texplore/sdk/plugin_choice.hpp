// The one reader of a plugin choice in YAML, shared by the host (the
// experiment file's env/agent parts) and plugins (a model's `learner`, a
// wrapper env's `env`), so both accept exactly the same forms:
//   learner: m5_tree
//   learner: {name: m5_tree, params: {min_examples_to_split: 4}}
//   learner: {name: my_gp, file: ../build/plugins/tx_my_gp.so, params: {...}}
// `file` is relative to the YAML file the choice is written in.
#pragma once

#include <string>

#include "texplore/abi.h"
#include "texplore/sdk/error.hpp"

namespace tx {

struct PluginChoiceText {
  std::string name;
  std::string file;                       // "" = found by name on the search path
  const tx_param_node* params = nullptr;  // the `params:` map, NULL when not given
};

// "file.yaml:LINE:COL: path: why" for a node of the tree.
inline std::string node_where(const tx_params_api* api, const tx_param_node* node) {
  const std::string loc = api->location(node), path = api->path(node);
  return (loc.empty() ? "" : loc + ": ") + (path.empty() ? "document" : path);
}

// Reads a plugin choice; throws ParameterError naming the place and cause.
inline PluginChoiceText parse_plugin_choice(const tx_params_api* api, const tx_param_node* node) {
  PluginChoiceText c;
  auto fail = [&](const tx_param_node* at, const std::string& why) {
    throw ParameterError(node_where(api, at) + ": " + why);
  };
  const tx_node_type type = api->type(node);
  if (type == TX_NODE_SCALAR) {
    c.name = api->scalar(node);
    if (c.name.empty()) fail(node, "expected a plugin name, got an empty string");
    return c;
  }
  if (type != TX_NODE_MAP) fail(node, "expected a plugin name or a map {name, params, file}");
  for (size_t i = 0; i < api->size(node); ++i) {
    const std::string key = api->key_at(node, i);
    if (key == "name" || key == "params" || key == "file") continue;
    const std::string path = api->path(node);
    const bool has_key_location =
        api->struct_size >= offsetof(tx_params_api, key_location) + sizeof(api->key_location) &&
        api->key_location != nullptr;
    const std::string loc = has_key_location ? api->key_location(node, i) : api->location(node);
    throw ParameterError((loc.empty() ? "" : loc + ": ") + (path.empty() ? key : path + "." + key) +
                         ": unknown key '" + key + "' (expected one of: name, params, file)");
  }
  const tx_param_node* name = api->get(node, "name");
  if (!name || api->type(name) == TX_NODE_NULL) fail(node, "missing required key 'name'");
  if (api->type(name) != TX_NODE_SCALAR || std::string(api->scalar(name)).empty())
    fail(name, "expected a plugin name");
  c.name = api->scalar(name);
  if (const tx_param_node* file = api->get(node, "file")) {
    if (api->type(file) != TX_NODE_SCALAR || std::string(api->scalar(file)).empty())
      fail(file, "expected a file path");
    c.file = api->scalar(file);
  }
  if (const tx_param_node* params = api->get(node, "params")) {
    const tx_node_type t = api->type(params);
    if (t != TX_NODE_MAP && t != TX_NODE_NULL) fail(params, "expected a map of parameters");
    c.params = params;
  }
  return c;
}

// The folder of the YAML file a node was read from ("" when the tree did not
// come from a file), for resolving a relative `file:`.
inline std::string node_folder(const tx_params_api* api, const tx_param_node* node) {
  std::string loc = api->location(node);
  // "path/to/file.yaml:LINE:COL": drop the two trailing numbers.
  for (int i = 0; i < 2; ++i) {
    const auto colon = loc.rfind(':');
    if (colon == std::string::npos) return "";
    loc.erase(colon);
  }
  const auto slash = loc.rfind('/');
  return slash == std::string::npos ? std::string(".") : loc.substr(0, slash);
}

}  // namespace tx
