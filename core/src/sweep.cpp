#include "texplore/core/sweep.hpp"

#include <algorithm>
#include <cstdint>
#include <set>

#include "texplore/sdk/error.hpp"

namespace texplore {
namespace {

[[noreturn]] void fail_at(const std::string& where, const std::string& what) {
  throw tx::ParameterError(where + ": " + what);
}

std::vector<std::string> split_path(const std::string& path, const std::string& where) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string seg = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (seg.empty()) fail_at(where, "sweep path '" + path + "' has an empty part");
    out.push_back(seg);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

// A deep copy of `n` whose paths start at `path`.
std::shared_ptr<ParamNode> rebase(const ParamNode& n, const std::string& path) {
  auto out = std::make_shared<ParamNode>(n);
  out->path = path;
  for (size_t i = 0; i < out->items.size(); ++i) {
    const std::string p = n.type == TX_NODE_MAP ? (path.empty() ? "" : path + ".") + n.keys[i]
                                                : path + "[" + std::to_string(i) + "]";
    out->items[i] = rebase(*n.items[i], p);
  }
  return out;
}

std::shared_ptr<ParamNode> empty_map(const std::string& path, const std::string& where) {
  auto m = std::make_shared<ParamNode>();
  m->type = TX_NODE_MAP;
  m->path = path;
  m->location = where;
  return m;
}

std::string join(const std::vector<std::string>& segs, size_t n) {
  std::string s;
  for (size_t i = 0; i < n; ++i) s += (i ? "." : "") + segs[i];
  return s;
}

std::shared_ptr<const ParamNode> set_in(const ParamNode& node, const std::vector<std::string>& segs, size_t i,
                                        const std::shared_ptr<const ParamNode>& value, const std::string& where,
                                        const std::string& full) {
  const std::string here = join(segs, i);
  std::shared_ptr<ParamNode> out;
  const std::string& key = segs[i];
  if (node.type == TX_NODE_MAP) {
    out = std::make_shared<ParamNode>(node);
  } else if (node.type == TX_NODE_NULL) {
    out = empty_map(node.path, node.location.empty() ? where : node.location);
  } else if (node.type == TX_NODE_SCALAR && (key == "name" || key == "params" || key == "file")) {
    // `env: two_rooms` is short for `env: {name: two_rooms}`.
    out = empty_map(node.path, node.location);
    auto name = std::make_shared<ParamNode>(node);
    name->path = (node.path.empty() ? "" : node.path + ".") + "name";
    out->keys.push_back("name");
    out->key_locations.push_back(node.location);
    out->items.push_back(name);
  } else {
    fail_at(where, "sweep path '" + full + "': '" + here + "' is a " +
                       (node.type == TX_NODE_LIST ? "list" : "value") + ", not a map");
  }
  const std::string child_path = (out->path.empty() ? "" : out->path + ".") + key;
  size_t at = out->keys.size();
  for (size_t k = 0; k < out->keys.size(); ++k)
    if (out->keys[k] == key) at = k;
  if (i + 1 == segs.size()) {
    auto v = rebase(*value, child_path);
    if (at == out->keys.size()) {
      out->keys.push_back(key);
      out->key_locations.push_back(where);
      out->items.push_back(v);
    } else {
      out->items[at] = v;
    }
    return out;
  }
  if (at == out->keys.size()) {
    // Only maps whose keys are all optional may be created: a plugin's
    // `params`, and the sections with defaults for every key.
    const bool creatable = key == "params" || (i == 0 && (key == "architecture" || key == "experiment" ||
                                                          key == "plot"));
    if (!creatable) {
      std::string has;
      for (const auto& k : out->keys) has += (has.empty() ? "" : ", ") + k;
      fail_at(where, "sweep path '" + full + "' does not exist: " +
                         (here.empty() ? std::string("the file") : "'" + here + "'") + " has no key '" + key +
                         "'" + (has.empty() ? "" : " (it has: " + has + ")"));
    }
    out->keys.push_back(key);
    out->key_locations.push_back(where);
    out->items.push_back(empty_map(child_path, where));
    at = out->keys.size() - 1;
  }
  out->items[at] = set_in(*out->items[at], segs, i + 1, value, where, full);
  return out;
}

struct Setting {
  std::string path;
  std::string where;
  std::shared_ptr<const ParamNode> value;
};

struct GridAxis {
  std::string path;
  std::string where;
  std::vector<std::shared_ptr<const ParamNode>> values;
  std::string label;
};

struct Variant {
  std::string name;
  std::vector<Setting> settings;
};

uint64_t count_nodes(const ParamNode& n) {
  uint64_t count = 1;
  for (const auto& item : n.items) count += count_nodes(*item);
  return count;
}

std::string value_text(const ParamNode& v) { return v.type == TX_NODE_SCALAR ? v.scalar : to_yaml_text(v); }

void check_path_allowed(const std::string& path, const std::string& where) {
  if (path == "name" || path == "experiment.output" || path == "sweep" || path.rfind("sweep.", 0) == 0)
    fail_at(where, "sweep path '" + path + "' cannot be swept (it names the experiment or its output)");
}

std::vector<GridAxis> parse_grid(const ParamNode& map) {
  std::vector<GridAxis> axes;
  if (map.type == TX_NODE_NULL) return axes;
  if (map.type != TX_NODE_MAP) fail_at(map.location, map.path + ": expected a map of path: [values]");
  for (size_t i = 0; i < map.keys.size(); ++i) {
    GridAxis a;
    a.path = map.keys[i];
    a.where = i < map.key_locations.size() ? map.key_locations[i] : map.location;
    check_path_allowed(a.path, a.where);
    split_path(a.path, a.where);
    const ParamNode& list = *map.items[i];
    if (list.type != TX_NODE_LIST || list.items.empty())
      fail_at(list.location, "sweep path '" + a.path + "': expected a non-empty list of values");
    a.values = list.items;
    axes.push_back(std::move(a));
  }
  return axes;
}

std::vector<Setting> parse_settings(const ParamNode& map) {
  std::vector<Setting> out;
  if (map.type != TX_NODE_MAP) fail_at(map.location, map.path + ": expected a map of path: value");
  for (size_t i = 0; i < map.keys.size(); ++i) {
    Setting s;
    s.path = map.keys[i];
    s.where = i < map.key_locations.size() ? map.key_locations[i] : map.location;
    check_path_allowed(s.path, s.where);
    split_path(s.path, s.where);
    s.value = map.items[i];
    out.push_back(std::move(s));
  }
  return out;
}

bool name_char_ok(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '-' || c == '=' || c == '+' || c == ',';
}

// Shortest dotted suffix of each path that no other path shares.
void label_axes(std::vector<GridAxis>& axes) {
  for (auto& a : axes) {
    const auto segs = split_path(a.path, a.where);
    for (size_t n = 1; n <= segs.size(); ++n) {
      std::string suffix;
      for (size_t k = segs.size() - n; k < segs.size(); ++k) suffix += (suffix.empty() ? "" : ".") + segs[k];
      bool unique = true;
      for (const auto& b : axes) {
        if (&b == &a) continue;
        const std::string& p = b.path;
        if (p == suffix || (p.size() > suffix.size() && p.compare(p.size() - suffix.size(), suffix.size(), suffix) == 0 &&
                            p[p.size() - suffix.size() - 1] == '.'))
          unique = false;
      }
      a.label = suffix;
      if (unique) break;
    }
  }
}

}  // namespace

std::string safe_name(const std::string& s) {
  std::string out;
  for (char c : s) out += name_char_ok(c) ? c : '_';
  if (out.empty() || out == "." || out == "..") out = "_" + out;
  return out;
}

std::shared_ptr<const ParamNode> set_path(const std::shared_ptr<const ParamNode>& root, const std::string& path,
                                          const std::shared_ptr<const ParamNode>& value, const std::string& where) {
  const auto segs = split_path(path, where);
  return set_in(*root, segs, 0, value, where, path);
}

SweepPlan parse_sweep(const std::string& text, const std::string& origin) {
  auto root = parse_param_text(text, origin);
  SweepPlan plan;
  plan.file = origin;
  const ParamNode* sweep = root->type == TX_NODE_MAP ? root->get("sweep") : nullptr;
  if (!sweep) {
    SweepRun run;
    run.config = build_config(root, origin);
    run.name = run.config.name;
    plan.name = run.config.name;
    plan.output = run.config.experiment.output;
    plan.runs.push_back(std::move(run));
    return plan;
  }
  plan.is_sweep = true;
  if (sweep->type != TX_NODE_MAP) fail_at(sweep->location, "sweep: expected a map with grid and/or variants");

  // The base tree: the file without its sweep block.
  auto base = std::make_shared<ParamNode>(*root);
  for (size_t i = 0; i < base->keys.size(); ++i) {
    if (base->keys[i] != "sweep") continue;
    base->keys.erase(base->keys.begin() + static_cast<long>(i));
    base->items.erase(base->items.begin() + static_cast<long>(i));
    if (i < base->key_locations.size()) base->key_locations.erase(base->key_locations.begin() + static_cast<long>(i));
    break;
  }

  std::vector<GridAxis> axes;
  std::vector<Variant> variants;
  // Keys other than grid/variants are grid paths too (`sweep: {a.b: [1, 2]}`).
  ParamNode shorthand;
  shorthand.type = TX_NODE_MAP;
  shorthand.path = "sweep";
  shorthand.location = sweep->location;
  for (size_t i = 0; i < sweep->keys.size(); ++i) {
    const std::string& k = sweep->keys[i];
    const ParamNode& v = *sweep->items[i];
    if (k == "grid") {
      auto g = parse_grid(v);
      axes.insert(axes.end(), g.begin(), g.end());
    } else if (k == "variants") {
      if (v.type != TX_NODE_LIST || v.items.empty())
        fail_at(v.location, "sweep.variants: expected a non-empty list of {name, set}");
      for (const auto& item : v.items) {
        if (item->type != TX_NODE_MAP) fail_at(item->location, item->path + ": expected a map {name, set}");
        Variant var;
        const ParamNode* n = item->get("name");
        if (!n || n->type != TX_NODE_SCALAR || n->scalar.empty())
          fail_at(item->location, item->path + ": a variant needs a name");
        for (char c : n->scalar)
          if (!name_char_ok(c) || c == '=' || c == '+')
            fail_at(n->location, n->path + ": variant name '" + n->scalar +
                                     "' may only use letters, digits, '.', '_' and '-' (it names a folder)");
        var.name = n->scalar;
        ParamNode rest;
        rest.type = TX_NODE_MAP;
        rest.path = item->path;
        rest.location = item->location;
        for (size_t j = 0; j < item->keys.size(); ++j) {
          const std::string& vk = item->keys[j];
          if (vk == "name" || vk == "description") continue;
          if (vk == "set") {
            auto s = parse_settings(*item->items[j]);
            var.settings.insert(var.settings.end(), s.begin(), s.end());
          } else {
            rest.keys.push_back(vk);
            rest.key_locations.push_back(j < item->key_locations.size() ? item->key_locations[j] : item->location);
            rest.items.push_back(item->items[j]);
          }
        }
        if (!rest.keys.empty()) {
          auto s = parse_settings(rest);
          var.settings.insert(var.settings.end(), s.begin(), s.end());
        }
        for (const auto& other : variants)
          if (other.name == var.name) fail_at(n->location, n->path + ": duplicate variant name '" + var.name + "'");
        variants.push_back(std::move(var));
      }
    } else {
      shorthand.keys.push_back(k);
      shorthand.key_locations.push_back(i < sweep->key_locations.size() ? sweep->key_locations[i] : sweep->location);
      shorthand.items.push_back(sweep->items[i]);
    }
  }
  if (!shorthand.keys.empty()) {
    auto g = parse_grid(shorthand);
    axes.insert(axes.end(), g.begin(), g.end());
  }
  for (size_t a = 0; a < axes.size(); ++a)
    for (size_t b = 0; b < a; ++b)
      if (axes[a].path == axes[b].path) fail_at(axes[a].where, "sweep path '" + axes[a].path + "' is listed twice");
  if (axes.empty() && variants.empty()) fail_at(sweep->location, "sweep: needs a grid or variants");
  label_axes(axes);

  size_t combos = 1;
  for (const auto& a : axes) {
    combos *= a.values.size();
    if (combos > 10000) fail_at(sweep->location, "sweep: more than 10000 runs");
  }
  if (variants.empty()) variants.push_back(Variant{});
  if (combos * variants.size() > 10000) fail_at(sweep->location, "sweep: more than 10000 runs");
  // Every run holds its own copy of each value it sets (the copy's paths are
  // the run's): bounded, so that a value built from aliases is not multiplied
  // by thousands of runs.
  uint64_t axis_copies = 0;
  for (const auto& a : axes) {
    uint64_t values = 0;
    for (const auto& v : a.values) values += count_nodes(*v);
    axis_copies += (combos / a.values.size()) * values;
  }
  uint64_t copies = 0;
  for (const auto& var : variants) {
    uint64_t values = 0;
    for (const auto& set : var.settings) values += count_nodes(*set.value);
    copies += combos * values + axis_copies;
  }
  if (copies > sweep_copied_values_limit)
    fail_at(sweep->location, "sweep: its runs would hold " + std::to_string(copies) +
                                 " values copied from the sweep, more than " +
                                 std::to_string(sweep_copied_values_limit) + " (the limit)");

  std::set<std::string> names;
  for (const auto& var : variants) {
    std::vector<size_t> idx(axes.size(), 0);
    for (size_t c = 0; c < combos; ++c) {
      SweepRun run;
      std::shared_ptr<const ParamNode> tree = base;
      std::vector<std::string> parts;
      if (!var.name.empty()) parts.push_back(var.name);
      for (const auto& s : var.settings) {
        tree = set_path(tree, s.path, s.value, s.where);
        run.assignments.emplace_back(s.path, to_yaml_text(*s.value));
      }
      for (size_t a = 0; a < axes.size(); ++a) {
        const auto& v = axes[a].values[idx[a]];
        tree = set_path(tree, axes[a].path, v, axes[a].where);
        run.assignments.emplace_back(axes[a].path, to_yaml_text(*v));
        parts.push_back(axes[a].label + "=" + value_text(*v));
      }
      std::string name;
      for (const auto& p : parts) name += (name.empty() ? "" : ",") + p;
      run.name = safe_name(name);
      try {
        run.config = build_config(tree, origin);
      } catch (const tx::Error& e) {
        throw tx::Error(e.status(), std::string(e.what()) + " (in sweep run '" + run.name + "')");
      }
      if (!names.insert(run.name).second)
        fail_at(sweep->location, "sweep: two runs would both be named '" + run.name +
                                     "' (values that differ only in characters outside [A-Za-z0-9._=+-])");
      if (plan.runs.empty()) {
        plan.name = run.config.name;
        plan.output = run.config.experiment.output;
      }
      run.config.experiment.output = plan.output + "/" + run.name;
      run.config.name = run.name;
      plan.runs.push_back(std::move(run));
      // Odometer over the grid, last axis fastest.
      for (size_t a = axes.size(); a-- > 0;) {
        if (++idx[a] < axes[a].values.size()) break;
        idx[a] = 0;
      }
    }
  }
  return plan;
}

void select_runs(SweepPlan& plan, const std::vector<std::string>& names) {
  if (names.empty()) return;
  const std::string where = plan.file.empty() ? std::string("experiment") : plan.file;
  if (!plan.is_sweep)
    throw tx::Error(TX_ERR_INVALID_ARGUMENT,
                    where + ": --run '" + names.front() + "': the file has no sweep: block, so no runs to choose from");
  auto chooses = [](const std::string& name, const std::string& run) {
    const std::string n = safe_name(name);
    return run == n || run.compare(0, n.size() + 1, n + ",") == 0;
  };
  for (const auto& name : names) {
    bool any = false;
    for (const auto& run : plan.runs) any = any || chooses(name, run.name);
    if (any) continue;
    std::string list;
    for (size_t i = 0; i < plan.runs.size() && i < 12; ++i) list += (i ? ", " : "") + plan.runs[i].name;
    if (plan.runs.size() > 12) list += ", ... ('texplore sweep --list' lists them all)";
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, where + ": --run '" + name + "': no run or variant of that name (the runs: " +
                                                 list + ")");
  }
  std::vector<std::string> all;
  for (const auto& run : plan.runs) all.push_back(run.name);
  std::vector<SweepRun> chosen;
  for (auto& run : plan.runs) {
    bool keep = false;
    for (const auto& name : names) keep = keep || chooses(name, run.name);
    if (keep) chosen.push_back(std::move(run));
  }
  plan.partial = chosen.size() < plan.runs.size();
  plan.file_runs.clear();
  if (plan.partial) plan.file_runs = std::move(all);
  plan.runs = std::move(chosen);
}

SweepPlan load_sweep(const std::string& file) {
  const std::string text = read_text_file(file, "experiment file", yaml_limits::text_bytes);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw tx::ParameterError(file + ": the experiment file is empty");
  return parse_sweep(text, file);
}

}  // namespace texplore
