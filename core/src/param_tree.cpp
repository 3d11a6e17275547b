#include "texplore/core/param_tree.hpp"

#include <algorithm>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <sstream>
#include <vector>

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

// Whether `s` is UTF-8 (RFC 3629: no overlong forms, surrogates or code
// points above U+10FFFF). YAML is Unicode; other bytes would not survive
// being written back (the emitter replaces them), so they are refused.
bool valid_utf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const auto* end = p + s.size();
  while (p < end) {
    const unsigned char c = *p;
    if (c < 0x80) {
      ++p;
      continue;
    }
    size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) n = 1;
    else if (c == 0xE0) n = 2, lo = 0xA0;
    else if (c == 0xED) n = 2, hi = 0x9F;
    else if (c >= 0xE1 && c <= 0xEF) n = 2;
    else if (c == 0xF0) n = 3, lo = 0x90;
    else if (c == 0xF4) n = 3, hi = 0x8F;
    else if (c >= 0xF1 && c <= 0xF3) n = 3;
    else return false;
    if (static_cast<size_t>(end - p) <= n) return false;
    if (p[1] < lo || p[1] > hi) return false;
    for (size_t i = 2; i <= n; ++i)
      if (p[i] < 0x80 || p[i] > 0xBF) return false;
    p += n + 1;
  }
  return true;
}

std::string size_text(size_t bytes) {
  if (bytes % (size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// Builds the tree from yaml-cpp's parse events rather than from YAML::Load's
// node graph: there aliases are shared nodes, so a self-referencing alias is a
// cycle and a few lines of nested aliases a graph whose tree has billions of
// nodes. Here an alias is copied into the tree where it is used, counted
// against yaml_limits like any other node, and every limit stops the parse
// the moment it is reached. yaml-cpp stays behind this file: no public header
// names its types, so the host library links it privately.
class TreeBuilder final : public YAML::EventHandler {
 public:
  explicit TreeBuilder(const std::string& origin) : origin_(origin) {}

  std::shared_ptr<const ParamNode> root() const { return root_; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnAnchor(const YAML::Mark&, const std::string& name) override { anchor_name_ = name; }

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (expecting_key()) fail_key(mark);
    complete(mark, make_node(mark, TX_NODE_NULL, place()), anchor);
  }

  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    if (!valid_utf8(value)) {
      const std::string path = expecting_key() ? stack_.back().node->path : place();
      throw tx::ParameterError(location_of(mark, origin_) + ": " + (path.empty() ? "document" : path) +
                               ": the text is not valid UTF-8 (YAML is Unicode)");
    }
    if (expecting_key()) {
      if (anchor != YAML::NullAnchor) {
        // An anchored key is a value an alias elsewhere may use.
        auto key = std::make_shared<ParamNode>();
        key->type = TX_NODE_SCALAR;
        key->scalar = value;
        key->location = location_of(mark, origin_);
        register_anchor(anchor, key);
      }
      take_key(mark, value);
      return;
    }
    auto node = make_node(mark, TX_NODE_SCALAR, place());
    count_text(mark, value.size());
    node->scalar = value;
    complete(mark, std::move(node), anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (open_anchors_.count(anchor))
      throw tx::ParameterError(location_of(mark, origin_) + ": alias *" + anchor_name(anchor) +
                               " refers to a node that contains it (a cycle)");
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end())  // yaml-cpp refuses undefined anchors itself
      throw tx::ParameterError(location_of(mark, origin_) + ": alias *" + anchor_name(anchor) + " is not defined");
    if (expecting_key()) {
      if (it->second->type != TX_NODE_SCALAR) fail_key(mark);
      take_key(mark, it->second->scalar);
      return;
    }
    attach(mark, copy_tree(*it->second, mark, place(), stack_.size()));
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, TX_NODE_LIST, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, TX_NODE_MAP, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    std::shared_ptr<ParamNode> node;
    YAML::Mark mark;
    YAML::anchor_t anchor = YAML::NullAnchor;
    bool has_key = false;  // maps: the key of the next value has been read
    std::string key, key_location;
    std::set<std::string> keys_seen;
  };

  bool expecting_key() const {
    return !stack_.empty() && stack_.back().node->type == TX_NODE_MAP && !stack_.back().has_key;
  }

  // The dotted path of the node that comes next.
  std::string place() const {
    if (stack_.empty()) return "";
    const Frame& top = stack_.back();
    if (top.node->type == TX_NODE_LIST) return top.node->path + "[" + std::to_string(top.node->items.size()) + "]";
    return join_path(top.node->path, top.key);
  }

  [[noreturn]] void fail_key(const YAML::Mark& mark) const {
    const std::string& path = stack_.back().node->path;
    throw tx::ParameterError(location_of(mark, origin_) + ": " + (path.empty() ? "document" : path) +
                             ": map keys must be plain names");
  }

  void take_key(const YAML::Mark& mark, const std::string& key) {
    Frame& top = stack_.back();
    if (!top.keys_seen.insert(key).second)
      throw tx::ParameterError(location_of(mark, origin_) + ": " + join_path(top.node->path, key) + ": duplicate key");
    top.key = key;
    top.key_location = location_of(mark, origin_);
    top.has_key = true;
  }

  void count_text(const YAML::Mark& mark, size_t bytes) {
    text_bytes_ += bytes;
    if (text_bytes_ > yaml_limits::tree_text_bytes)
      throw tx::ParameterError(location_of(mark, origin_) + ": the YAML expands to more than " +
                               size_text(yaml_limits::tree_text_bytes) +
                               " of text (the limit; each use of an alias counts)");
  }

  std::shared_ptr<ParamNode> make_node(const YAML::Mark& mark, tx_node_type type, std::string path) {
    if (++nodes_ > yaml_limits::nodes)
      throw tx::ParameterError(location_of(mark, origin_) + ": the YAML expands to more than " +
                               std::to_string(yaml_limits::nodes) + " values (the limit; each use of an alias counts)");
    auto node = std::make_shared<ParamNode>();
    node->type = type;
    node->location = location_of(mark, origin_);
    node->path = std::move(path);
    count_text(mark, node->location.size() + node->path.size());
    return node;
  }

  // The path is left out: at this depth it would be longer than the line.
  void check_depth(const YAML::Mark& mark, size_t depth) const {
    if (depth > yaml_limits::depth)
      throw tx::ParameterError(location_of(mark, origin_) + ": lists and maps nested deeper than " +
                               std::to_string(yaml_limits::depth) + " levels (the limit)");
  }

  void open(const YAML::Mark& mark, tx_node_type type, YAML::anchor_t anchor) {
    if (expecting_key()) fail_key(mark);
    auto node = make_node(mark, type, place());
    check_depth(mark, stack_.size() + 1);
    Frame frame;
    frame.node = std::move(node);
    frame.mark = mark;
    frame.anchor = anchor;
    if (anchor != YAML::NullAnchor) {
      names_[anchor] = anchor_name_;
      open_anchors_.insert(anchor);
    }
    stack_.push_back(std::move(frame));
  }

  void close() {
    Frame frame = std::move(stack_.back());
    stack_.pop_back();
    if (frame.anchor != YAML::NullAnchor) open_anchors_.erase(frame.anchor);
    complete(frame.mark, std::move(frame.node), frame.anchor);
  }

  void complete(const YAML::Mark& mark, std::shared_ptr<ParamNode> node, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) register_anchor(anchor, node);
    attach(mark, std::move(node));
  }

  void register_anchor(YAML::anchor_t anchor, std::shared_ptr<const ParamNode> node) {
    if (!names_.count(anchor)) names_[anchor] = anchor_name_;
    anchors_[anchor] = std::move(node);
  }

  std::string anchor_name(YAML::anchor_t anchor) const {
    const auto it = names_.find(anchor);
    return it == names_.end() ? std::to_string(anchor) : it->second;
  }

  void check_items(const YAML::Mark& mark, const ParamNode& container) const {
    if (container.items.size() >= yaml_limits::items)
      throw tx::ParameterError(location_of(mark, origin_) + ": " +
                               (container.path.empty() ? "document" : container.path) + ": a " +
                               (container.type == TX_NODE_MAP ? "map" : "list") + " with more than " +
                               std::to_string(yaml_limits::items) + " entries (the limit)");
  }

  void attach(const YAML::Mark& mark, std::shared_ptr<ParamNode> node) {
    if (stack_.empty()) {
      root_ = std::move(node);
      return;
    }
    Frame& top = stack_.back();
    ParamNode& parent = *top.node;
    check_items(mark, parent);
    if (parent.type == TX_NODE_MAP) {
      // A key with no value (`key:`) has no place of its own; point at the key.
      if (node->type == TX_NODE_NULL) node->location = top.key_location;
      count_text(mark, top.key.size() + top.key_location.size());
      parent.keys.push_back(std::move(top.key));
      parent.key_locations.push_back(std::move(top.key_location));
      top.key.clear();
      top.key_location.clear();
      top.has_key = false;
    }
    parent.items.push_back(std::move(node));
  }

  // A copy of an anchored node where an alias uses it: its own paths, the
  // original's locations (as yaml-cpp's shared node had). `depth` is the
  // number of lists and maps already open around it.
  std::shared_ptr<ParamNode> copy_tree(const ParamNode& from, const YAML::Mark& mark, std::string path,
                                       size_t depth) {
    auto out = make_node(mark, from.type, std::move(path));
    out->location = from.location;
    out->scalar = from.scalar;
    count_text(mark, out->scalar.size());
    if (from.type != TX_NODE_LIST && from.type != TX_NODE_MAP) return out;
    check_depth(mark, depth + 1);
    out->keys = from.keys;
    out->key_locations = from.key_locations;
    for (size_t i = 0; i < from.keys.size(); ++i) count_text(mark, from.keys[i].size() + from.key_locations[i].size());
    out->items.reserve(from.items.size());
    for (size_t i = 0; i < from.items.size(); ++i) {
      std::string child = from.type == TX_NODE_MAP ? join_path(out->path, from.keys[i])
                                                   : out->path + "[" + std::to_string(i) + "]";
      out->items.push_back(copy_tree(*from.items[i], mark, std::move(child), depth + 1));
    }
    return out;
  }

  const std::string& origin_;
  std::vector<Frame> stack_;
  std::shared_ptr<const ParamNode> root_;
  std::map<YAML::anchor_t, std::shared_ptr<const ParamNode>> anchors_;  // complete nodes only
  std::set<YAML::anchor_t> open_anchors_;                               // nodes still being read
  std::map<YAML::anchor_t, std::string> names_;
  std::string anchor_name_;  // of the node whose event comes next
  size_t nodes_ = 0;
  size_t text_bytes_ = 0;
};

// Refuses a second document, which would otherwise be silently ignored.
class SecondDocumentProbe final : public YAML::EventHandler {
 public:
  explicit SecondDocumentProbe(const std::string& origin) : origin_(origin) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    throw tx::ParameterError(location_of(mark, origin_) +
                             ": a second YAML document starts here (the text may hold only one)");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  const std::string& origin_;
};

}  // namespace

std::shared_ptr<const ParamNode> parse_param_text(const std::string& text,
                                                  const std::string& origin) {
  if (text.size() > yaml_limits::text_bytes)
    throw tx::ParameterError(origin + ": the YAML text is larger than " + size_text(yaml_limits::text_bytes) +
                             " (the limit)");
  try {
    std::istringstream in(text.empty() ? std::string("{}") : text);
    YAML::Parser parser(in);
    TreeBuilder builder(origin);
    if (!parser.HandleNextDocument(builder)) {
      // Only comments or blanks: a null document.
      auto empty = std::make_shared<ParamNode>();
      empty->location = origin;
      return empty;
    }
    SecondDocumentProbe probe(origin);
    parser.HandleNextDocument(probe);
    return builder.root();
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
// A scalar or key as text that reads back as itself inside a flow list or
// map: emitted as the item of a flow list, so that the emitter quotes what
// flow context needs (",", "[", "]", "{", "}"), which it leaves plain for a
// scalar on its own ("a, b" would come back as two items).
std::string flow_scalar(const std::string& text) {
  YAML::Emitter e;
  // yaml-cpp 0.7 leaves a control character such as a trailing '\r' in a
  // plain scalar, which then reads back without it: such text goes double
  // quoted, where the emitter escapes it.
  const bool control = std::any_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
  e << YAML::Flow << YAML::BeginSeq;
  if (control) e << YAML::DoubleQuoted;
  e << text << YAML::EndSeq;
  const std::string list = e.c_str();
  return list.substr(1, list.size() - 2);
}

void render(const ParamNode& n, std::ostringstream& os) {
  switch (n.type) {
    case TX_NODE_NULL: os << "null"; break;
    case TX_NODE_SCALAR: os << flow_scalar(n.scalar); break;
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
        os << flow_scalar(n.keys[i]) << ": ";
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
