#include "texplore/core/param_tree.hpp"

#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>

#include "texplore/sdk/error.hpp"

namespace texplore {

const ParamNode* ParamNode::get(const std::string& key) const {
  if (type != TX_NODE_MAP) return nullptr;
  for (size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == key) return items[i].get();
  return nullptr;
}

namespace {

std::string location_of(const YAML::Mark& m, const std::string& file) {
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// yaml-cpp stays behind this file: no public header names its types, so
// the host library links it privately.
std::shared_ptr<const ParamNode> param_tree_from_yaml(const YAML::Node& node, const std::string& file,
                                                      const std::string& path) {
  auto out = std::make_shared<ParamNode>();
  out->location = location_of(node.Mark(), file);
  out->path = path;
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out->type = TX_NODE_NULL;
      break;
    case YAML::NodeType::Scalar:
      out->type = TX_NODE_SCALAR;
      out->scalar = node.Scalar();
      break;
    case YAML::NodeType::Sequence: {
      out->type = TX_NODE_LIST;
      size_t i = 0;
      for (const auto& item : node)
        out->items.push_back(param_tree_from_yaml(item, file, path + "[" + std::to_string(i++) + "]"));
      break;
    }
    case YAML::NodeType::Map: {
      out->type = TX_NODE_MAP;
      std::set<std::string> seen;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar())
          throw tx::ParameterError(location_of(kv.first.Mark(), file) + ": " +
                                   (path.empty() ? "document" : path) + ": map keys must be plain names");
        const std::string key = kv.first.Scalar();
        if (!seen.insert(key).second)
          throw tx::ParameterError(location_of(kv.first.Mark(), file) + ": " + join_path(path, key) +
                                   ": duplicate key");
        out->keys.push_back(key);
        out->key_locations.push_back(location_of(kv.first.Mark(), file));
        auto child = param_tree_from_yaml(kv.second, file, join_path(path, key));
        // A key with no value (`key:`) has no mark of its own; point at the key.
        if (kv.second.IsNull()) std::const_pointer_cast<ParamNode>(child)->location = location_of(kv.first.Mark(), file);
        out->items.push_back(std::move(child));
      }
      break;
    }
  }
  return out;
}

}  // namespace

std::shared_ptr<const ParamNode> parse_param_text(const std::string& text,
                                                  const std::string& origin) {
  try {
    YAML::Node node = YAML::Load(text.empty() ? std::string("{}") : text);
    return param_tree_from_yaml(node, origin, "");
  } catch (const YAML::Exception& e) {
    throw tx::ParameterError(location_of(e.mark, origin) + ": malformed YAML: " + e.msg);
  }
}

std::shared_ptr<const ParamNode> apply_overrides(const std::shared_ptr<const ParamNode>& base,
                                                 const std::vector<std::string>& overrides,
                                                 const std::string& origin) {
  if (overrides.empty()) return base;
  auto out = std::make_shared<ParamNode>();
  if (base) *out = *base;
  if (out->type == TX_NODE_NULL) {
    out->type = TX_NODE_MAP;
    if (out->location.empty()) out->location = origin;
  }
  if (out->type != TX_NODE_MAP)
    throw tx::ParameterError(out->location + ": " + out->path + ": parameters must be a map");
  for (const auto& ov : overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0)
      throw tx::ParameterError(origin + ": override '" + ov + "' is not of the form key=value");
    const std::string key = ov.substr(0, eq);
    auto value = parse_param_text(ov.substr(eq + 1), origin + " (override " + key + ")");
    auto child = std::make_shared<ParamNode>(*value);
    child->path = out->path.empty() ? key : out->path + "." + key;
    child->location = origin + " (override " + key + ")";
    bool replaced = false;
    for (size_t i = 0; i < out->keys.size(); ++i) {
      if (out->keys[i] == key) {
        out->items[i] = child;
        replaced = true;
      }
    }
    if (!replaced) {
      out->keys.push_back(key);
      out->key_locations.push_back(child->location);
      out->items.push_back(child);
    }
  }
  return out;
}

namespace {
void render(const ParamNode& n, std::ostringstream& os) {
  switch (n.type) {
    case TX_NODE_NULL: os << "null"; break;
    case TX_NODE_SCALAR: {
      YAML::Emitter e;
      e << YAML::Flow << n.scalar;
      os << e.c_str();
      break;
    }
    case TX_NODE_LIST:
      os << "[";
      for (size_t i = 0; i < n.items.size(); ++i) {
        if (i) os << ", ";
        render(*n.items[i], os);
      }
      os << "]";
      break;
    case TX_NODE_MAP:
      os << "{";
      for (size_t i = 0; i < n.items.size(); ++i) {
        if (i) os << ", ";
        os << n.keys[i] << ": ";
        render(*n.items[i], os);
      }
      os << "}";
      break;
  }
}

// tx_params_api over ParamNode. Nodes are immutable, so every call is [any].
tx_node_type api_type(const tx_param_node* n) { return n ? ParamNode::from(n)->type : TX_NODE_NULL; }
const char* api_scalar(const tx_param_node* n) {
  return n && ParamNode::from(n)->type == TX_NODE_SCALAR ? ParamNode::from(n)->scalar.c_str() : "";
}
size_t api_size(const tx_param_node* n) { return n ? ParamNode::from(n)->items.size() : 0; }
const tx_param_node* api_at(const tx_param_node* n, size_t i) {
  if (!n || i >= ParamNode::from(n)->items.size()) return nullptr;
  return ParamNode::from(n)->items[i]->c();
}
const char* api_key_at(const tx_param_node* n, size_t i) {
  if (!n || i >= ParamNode::from(n)->keys.size()) return nullptr;
  return ParamNode::from(n)->keys[i].c_str();
}
const tx_param_node* api_get(const tx_param_node* n, const char* key) {
  if (!n || !key) return nullptr;
  const ParamNode* c = ParamNode::from(n)->get(key);
  return c ? c->c() : nullptr;
}
const char* api_location(const tx_param_node* n) { return n ? ParamNode::from(n)->location.c_str() : ""; }
const char* api_path(const tx_param_node* n) { return n ? ParamNode::from(n)->path.c_str() : ""; }
const char* api_key_location(const tx_param_node* n, size_t i) {
  if (!n || i >= ParamNode::from(n)->key_locations.size()) return "";
  return ParamNode::from(n)->key_locations[i].c_str();
}
}  // namespace

std::string to_yaml_text(const ParamNode& node) {
  std::ostringstream os;
  render(node, os);
  return os.str();
}

const tx_params_api* params_api() {
  static const tx_params_api api = [] {
    tx_params_api a{};
    a.struct_size = sizeof(a);
    a.type = api_type;
    a.scalar = api_scalar;
    a.size = api_size;
    a.at = api_at;
    a.key_at = api_key_at;
    a.get = api_get;
    a.location = api_location;
    a.path = api_path;
    a.key_location = api_key_location;
    return a;
  }();
  return &api;
}

}  // namespace texplore
