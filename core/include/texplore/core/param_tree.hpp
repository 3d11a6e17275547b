// An immutable tree of YAML values with their source locations; it is what a
// plugin sees through tx_params_api (a ParamNode* is a tx_param_node*).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "texplore/abi.h"

namespace texplore {

// Always held by shared_ptr (make_shared), so a raw tx_param_node* handed back
// by a plugin can be turned into an owning reference again.
class ParamNode : public std::enable_shared_from_this<ParamNode> {
 public:
  tx_node_type type = TX_NODE_NULL;
  std::string scalar;    // for scalars
  std::string location;  // "file:line:col"
  std::string path;      // dotted path from the document root
  std::vector<std::string> keys;                        // maps, in order
  std::vector<std::string> key_locations;               // "file:line:col" of each key
  std::vector<std::shared_ptr<const ParamNode>> items;  // list items / map values

  const ParamNode* get(const std::string& key) const;
  const tx_param_node* c() const { return reinterpret_cast<const tx_param_node*>(this); }
  static const ParamNode* from(const tx_param_node* n) {
    return reinterpret_cast<const ParamNode*>(n);
  }
};

// Parses YAML text, keeping every node's 1-based line:col; throws tx::Error
// "origin:line:col: cause" when malformed.
std::shared_ptr<const ParamNode> parse_param_text(const std::string& text,
                                                  const std::string& origin);
// A copy of `base` (a map or null) with "key=value" overrides applied; the
// value is parsed as YAML. Throws tx::ParameterError on a malformed override.
std::shared_ptr<const ParamNode> apply_overrides(const std::shared_ptr<const ParamNode>& base,
                                                 const std::vector<std::string>& overrides,
                                                 const std::string& origin);
// Renders a tree back to YAML flow text (resolved configurations).
std::string to_yaml_text(const ParamNode& node);

// The tx_params_api the host hands to plugins.
const tx_params_api* params_api();

}  // namespace texplore
