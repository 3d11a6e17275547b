// An immutable tree of YAML values with their source locations; it is what a
// plugin sees through tx_params_api (a ParamNode* is a tx_param_node*).
#pragma once

#include <cstddef>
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

// Bounds on any YAML text the host turns into a tree (experiment files,
// overrides, parameter text), far above what a real experiment file needs:
// they exist so that a hostile or broken file gets an error instead of
// exhausting memory, time or the stack. docs/reliability.md lists them.
namespace yaml_limits {
inline constexpr size_t text_bytes = size_t{1} << 20;  // 1 MiB of YAML text (also the file size limit)
inline constexpr size_t nodes = 200000;                // values in the tree, each use of an alias counted
inline constexpr size_t depth = 64;                    // lists and maps nested inside one another
inline constexpr size_t items = 100000;                // entries of one list or map
// The text the tree holds: values, keys and every node's path and location,
// so that aliases of one long value or long keys above many values stay bounded.
inline constexpr size_t tree_text_bytes = size_t{64} << 20;
}  // namespace yaml_limits

// Parses YAML text, keeping every node's 1-based line:col; throws tx::Error
// "origin:line:col: cause" when malformed, when it holds more than one
// document, when an alias refers to a node containing it, or when it exceeds
// a yaml_limits bound (naming the limit).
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
