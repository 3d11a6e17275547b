#include "texplore/core/config.hpp"

#include "cpu_pinning.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "texplore/sdk/error.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk/params.hpp"
#include "texplore/sdk/plugin_choice.hpp"

namespace fs = std::filesystem;

namespace texplore {
namespace {

[[noreturn]] void fail(const ParamNode& n, const std::string& why) {
  throw tx::ParameterError(n.location + ": " + (n.path.empty() ? "document" : n.path) + ": " + why);
}

void allow_keys(const ParamNode& map, const std::vector<std::string>& allowed) {
  if (map.type == TX_NODE_NULL) return;
  if (map.type != TX_NODE_MAP) fail(map, "expected a map");
  for (size_t i = 0; i < map.keys.size(); ++i) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == map.keys[i];
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      ParamNode where = *map.items[i];
      if (i < map.key_locations.size()) where.location = map.key_locations[i];
      fail(where, "unknown key '" + map.keys[i] + "' (expected one of: " + list + ")");
    }
  }
}

const ParamNode* child(const ParamNode& map, const std::string& key) {
  return map.type == TX_NODE_MAP ? map.get(key) : nullptr;
}

const ParamNode& require(const ParamNode& map, const std::string& key) {
  const ParamNode* c = child(map, key);
  if (!c || c->type == TX_NODE_NULL) {
    ParamNode where = map;
    where.path = map.path.empty() ? key : map.path + "." + key;
    fail(where, "missing required key '" + key + "'");
  }
  return *c;
}

std::string scalar(const ParamNode& n, const std::string& what) {
  if (n.type != TX_NODE_SCALAR) fail(n, "expected " + what);
  return n.scalar;
}

template <class T>
T get_uint(const ParamNode& map, const std::string& key, T def, long long min, long long max) {
  const ParamNode* c = child(map, key);
  if (!c) return def;
  long long v = 0;
  if (!tx::parse::integer(scalar(*c, "an integer"), v)) fail(*c, "expected an integer, got '" + c->scalar + "'");
  if (v < min || v > max)
    fail(*c, "value " + std::to_string(v) + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return static_cast<T>(v);
}

double get_real(const ParamNode& map, const std::string& key, double def, double min, double max) {
  const ParamNode* c = child(map, key);
  if (!c) return def;
  double v = 0;
  if (!tx::parse::real(scalar(*c, "a number"), v)) fail(*c, "expected a number, got '" + c->scalar + "'");
  if (v < min || v > max) {
    std::ostringstream os;
    os << "value " << v << " is outside [" << min << ", " << max << "]";
    fail(*c, os.str());
  }
  return v;
}

bool get_bool(const ParamNode& map, const std::string& key, bool def) {
  const ParamNode* c = child(map, key);
  if (!c) return def;
  bool v = false;
  if (!tx::parse::boolean(scalar(*c, "true or false"), v)) fail(*c, "expected true or false, got '" + c->scalar + "'");
  return v;
}

std::string get_string(const ParamNode& map, const std::string& key, const std::string& def) {
  const ParamNode* c = child(map, key);
  if (!c) return def;
  return scalar(*c, "a string");
}

std::string resolve_path(const std::string& p, const std::string& config_file) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(config_file).parent_path() / p).lexically_normal().string();
}

std::shared_ptr<const ParamNode> empty_params(const ParamNode& at, const std::string& path) {
  auto empty = std::make_shared<ParamNode>();
  empty->type = TX_NODE_MAP;
  empty->location = at.location;
  empty->path = path;
  return empty;
}

// The SDK's reader (tx::parse_plugin_choice), so the experiment file and a
// plugin's nested choices accept the same forms.
PluginChoice plugin_choice(const ParamNode& node, const std::string& config_file) {
  const tx::PluginChoiceText text = tx::parse_plugin_choice(params_api(), node.c());
  PluginChoice c;
  c.location = node.location;
  c.path = node.path;
  c.name = text.name;
  if (!text.file.empty()) c.file = resolve_path(text.file, config_file);
  if (text.params) c.params = ParamNode::from(text.params)->shared_from_this();
  else c.params = empty_params(node, node.path + ".params");
  return c;
}

std::vector<std::string> string_list(const ParamNode& map, const std::string& key) {
  std::vector<std::string> out;
  const ParamNode* c = child(map, key);
  if (!c) return out;
  if (c->type == TX_NODE_SCALAR) return {c->scalar};
  if (c->type != TX_NODE_LIST) fail(*c, "expected a list of strings");
  for (const auto& item : c->items) out.push_back(scalar(*item, "a string"));
  return out;
}

}  // namespace

Config build_config(std::shared_ptr<const ParamNode> root, const std::string& file) {
  Config cfg;
  cfg.file = file;
  cfg.root = root;
  const ParamNode& r = *root;
  if (r.type != TX_NODE_MAP) fail(r, "an experiment file must be a map (env, agent, architecture, experiment)");
  // `sweep` is expanded before this (texplore/core/sweep.hpp); `plot` only
  // shapes what `texplore plot` draws.
  // `provenance` is written into config.resolved.yaml for the record only.
  allow_keys(r, {"name", "description", "plugins", "env", "agent", "architecture", "experiment", "sweep", "plot",
                 "provenance", "ros", "model_study"});
  cfg.name = get_string(r, "name", fs::path(file).stem().string());
  cfg.description = get_string(r, "description", "");

  if (const ParamNode* p = child(r, "plugins")) {
    allow_keys(*p, {"paths", "files"});
    for (const auto& s : string_list(*p, "paths")) cfg.plugin_paths.push_back(resolve_path(s, file));
    for (const auto& s : string_list(*p, "files")) cfg.plugin_files.push_back(resolve_path(s, file));
  }

  cfg.env = plugin_choice(require(r, "env"), file);
  // The ros_env parameters of `texplore ros-agent` (checked by ros_env's
  // schema when it runs); other commands leave the block alone.
  if (const ParamNode* ros = child(r, "ros")) {
    if (ros->type != TX_NODE_MAP && ros->type != TX_NODE_NULL)
      fail(*ros, "expected a map of ros_env parameters (timeout, namespace, discount, ...)");
    cfg.ros = ros->type == TX_NODE_MAP ? ros->shared_from_this() : empty_params(*ros, "ros");
  }
  const ParamNode& agent = require(r, "agent");
  allow_keys(agent, {"history", "model", "planner", "explorer"});
  cfg.history = get_uint<uint32_t>(agent, "history", 0, 0, 16);
  cfg.model = plugin_choice(require(agent, "model"), file);
  // A model study (texplore model-study) plans nothing: its files may leave
  // the planner out, and get uct_planner's defaults.
  const ParamNode* study = child(r, "model_study");
  if (const ParamNode* pl = child(agent, "planner"); pl || !study || study->type == TX_NODE_NULL) {
    cfg.planner = plugin_choice(require(agent, "planner"), file);
  } else {
    cfg.planner.name = "uct_planner";
    cfg.planner.params = empty_params(agent, "agent.planner.params");
    cfg.planner.location = agent.location;
    cfg.planner.path = "agent.planner";
  }
  if (const ParamNode* e = child(agent, "explorer")) cfg.explorer = plugin_choice(*e, file);
  else {
    cfg.explorer.name = "greedy";
    cfg.explorer.params = empty_params(agent, "agent.explorer.params");
    cfg.explorer.location = agent.location;
    cfg.explorer.path = "agent.explorer";
  }

  ArchitectureConfig& a = cfg.architecture;
  if (const ParamNode* arch = child(r, "architecture")) {
    allow_keys(*arch, {"type", "deterministic", "rollouts_per_step", "objective_rollouts", "planning_time",
                       "action_rate_hz", "planning_threads", "planning_slice", "cpus"});
    const std::string type = get_string(*arch, "type", "sequential");
    if (type == "sequential") a.type = ArchitectureType::sequential;
    else if (type == "rtmba") a.type = ArchitectureType::rtmba;
    else fail(*child(*arch, "type"), "expected sequential or rtmba, got '" + type + "'");
    a.deterministic = get_bool(*arch, "deterministic", a.deterministic);
    a.rollouts_per_step = get_uint<uint64_t>(*arch, "rollouts_per_step", a.rollouts_per_step, 1, 100000000);
    if (const ParamNode* o = child(*arch, "objective_rollouts")) {
      const std::string v = get_string(*arch, "objective_rollouts", "each");
      if (v == "each") a.share_objective_rollouts = false;
      else if (v == "shared") a.share_objective_rollouts = true;
      else fail(*o, "expected each or shared, got '" + v + "'");
    }
    a.planning_time = get_real(*arch, "planning_time", a.planning_time, 1e-6, 3600);
    a.action_rate_hz = get_real(*arch, "action_rate_hz", a.action_rate_hz, 0, 10000);
    a.planning_threads = get_uint<uint32_t>(*arch, "planning_threads", a.planning_threads, 1, 256);
    a.planning_slice = get_real(*arch, "planning_slice", a.planning_slice, 1e-5, 1.0);
    a.cpus = get_uint<uint32_t>(*arch, "cpus", a.cpus, 0, 1024);
    if (a.cpus > 0) {
      const size_t allowed = detail::allowed_cpus().size();
      if (a.cpus > allowed)
        fail(*child(*arch, "cpus"), std::to_string(a.cpus) + " CPUs asked for, but this process may use " +
                                        std::to_string(allowed));
    }
  }

  if (const ParamNode* ms = child(r, "model_study"); ms && ms->type != TX_NODE_NULL) {
    ModelStudyConfig& m = cfg.model_study;
    allow_keys(*ms, {"data_sets", "train_sizes", "test_size", "episode_steps", "seed"});
    m.present = true;
    m.data_sets = get_uint<uint32_t>(*ms, "data_sets", m.data_sets, 2, 10000);
    m.test_size = get_uint<uint32_t>(*ms, "test_size", m.test_size, 1, 10000000);
    m.episode_steps = get_uint<uint32_t>(*ms, "episode_steps", m.episode_steps, 1, 100000000);
    m.seed = get_uint<uint64_t>(*ms, "seed", m.seed, 0, static_cast<long long>(ExperimentLimits::max_seed));
    const ParamNode& sizes = require(*ms, "train_sizes");
    if (sizes.type != TX_NODE_LIST || sizes.items.empty())
      fail(sizes, "expected a non-empty list of training sizes, e.g. [100, 1000]");
    for (const auto& item : sizes.items) {
      long long v = 0;
      if (!tx::parse::integer(scalar(*item, "an integer"), v) || v < 1 || v > 10000000)
        fail(*item, "expected a training size in [1, 10000000], got '" + item->scalar + "'");
      if (!m.train_sizes.empty() && static_cast<uint32_t>(v) <= m.train_sizes.back())
        fail(*item, "training sizes must ascend, got " + std::to_string(v) + " after " +
                        std::to_string(m.train_sizes.back()));
      m.train_sizes.push_back(static_cast<uint32_t>(v));
    }
  }

  ExperimentConfig& x = cfg.experiment;
  if (const ParamNode* ex = child(r, "experiment")) {
    allow_keys(*ex, {"trials", "episodes", "max_steps", "seed", "output", "seed_experiences", "threshold",
                     "record_visits", "record_actions", "model_accuracy", "isolate", "call_timeout"});
    x.trials = get_uint<uint32_t>(*ex, "trials", x.trials, 1, ExperimentLimits::max_trials);
    x.episodes = get_uint<uint32_t>(*ex, "episodes", x.episodes, 1, ExperimentLimits::max_episodes);
    x.max_steps = get_uint<uint32_t>(*ex, "max_steps", x.max_steps, 0, 100000000);
    x.seed = get_uint<uint64_t>(*ex, "seed", x.seed, 0, static_cast<long long>(ExperimentLimits::max_seed));
    x.output = get_string(*ex, "output", "");
    // An empty folder name would put the results into '/'.
    if (const ParamNode* o = child(*ex, "output"); o && x.output.empty())
      fail(*o, "expected a folder, got an empty string (leave the key out for results/<name>)");
    x.seed_experiences = get_bool(*ex, "seed_experiences", x.seed_experiences);
    if (const ParamNode* t = child(*ex, "threshold"); t && t->type != TX_NODE_NULL)
      x.threshold = get_real(*ex, "threshold", 0, -1e300, 1e300);
    x.record_visits = get_bool(*ex, "record_visits", x.record_visits);
    if (const ParamNode* ra = child(*ex, "record_actions"); ra && ra->type != TX_NODE_NULL) {
      if (ra->type != TX_NODE_LIST) fail(*ra, "expected a list of action names, e.g. [PRESS]");
      x.record_actions.clear();
      x.record_actions_locations.clear();
      for (const auto& item : ra->items) {
        const std::string name = scalar(*item, "an action name");
        if (name.empty()) fail(*item, "expected an action name, got an empty string");
        if (std::find(x.record_actions.begin(), x.record_actions.end(), name) != x.record_actions.end())
          fail(*item, "action '" + name + "' is listed twice");
        x.record_actions.push_back(name);
        x.record_actions_locations.push_back(item->location);
      }
    }
    if (const ParamNode* ma = child(*ex, "model_accuracy"); ma && ma->type != TX_NODE_NULL) {
      allow_keys(*ma, {"every", "samples"});
      x.accuracy_every = get_uint<uint32_t>(*ma, "every", 25, 1, 100000000);
      x.accuracy_samples = get_uint<uint32_t>(*ma, "samples", x.accuracy_samples, 1, 10000000);
      x.accuracy_location = ma->location;
      if (a.type == ArchitectureType::rtmba && !a.deterministic)
        fail(*ma, "real-time RTMBA cannot stop to measure the model; use architecture.deterministic: true or the "
                  "sequential architecture");
    }
    if (const ParamNode* i = child(*ex, "isolate")) {
      bool on = false;
      const std::string v = scalar(*i, "true, false or auto");
      if (v == "auto") x.isolate = Isolation::automatic;
      else if (tx::parse::boolean(v, on)) x.isolate = on ? Isolation::isolated : Isolation::in_process;
      else fail(*i, "expected true, false or auto, got '" + v + "'");
    }
  }
  x.call_timeout = a.deterministic ? kDeterministicCallTimeout : kRealTimeCallTimeout;
  if (const ParamNode* ex = child(r, "experiment"))
    x.call_timeout = get_real(*ex, "call_timeout", x.call_timeout, 0, 1e6);
  if (x.output.empty()) x.output = "results/" + cfg.name;

  PlotConfig& pl = cfg.plot;
  if (const ParamNode* p = child(r, "plot")) {
    allow_keys(*p, {"window", "title", "heatmap", "book_figure", "book_result"});
    pl.window = get_uint<uint32_t>(*p, "window", pl.window, 1, 100000);
    pl.title = get_string(*p, "title", pl.title);
    pl.book_figure = get_string(*p, "book_figure", pl.book_figure);
    pl.book_result = get_string(*p, "book_result", pl.book_result);
    if (const ParamNode* h = child(*p, "heatmap")) {
      allow_keys(*h, {"x", "y", "episodes"});
      pl.heatmap_x = get_string(*h, "x", pl.heatmap_x);
      pl.heatmap_y = get_string(*h, "y", pl.heatmap_y);
      pl.heatmap_episodes = get_uint<uint32_t>(*h, "episodes", pl.heatmap_episodes, 1, 100000000);
    }
  }
  return cfg;
}

namespace {
std::string byte_size_text(size_t bytes) {
  if (bytes % (size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}
}  // namespace

std::string read_text_file(const std::string& file, const std::string& what, size_t max_bytes) {
  // Opened without blocking, so that a FIFO with no writer is refused rather
  // than waited on; the checks are made on the opened file itself.
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw tx::Error(TX_ERR_NOT_FOUND, file + ": cannot open " + what + ": " + std::strerror(err));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    throw tx::Error(TX_ERR_NOT_FOUND, file + ": cannot read " + what + ": " + std::strerror(err));
  }
  if (S_ISDIR(st.st_mode)) throw tx::Error(TX_ERR_NOT_FOUND, file + ": cannot read " + what + ": it is a folder");
  if (!S_ISREG(st.st_mode))
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, file + ": cannot read " + what +
                                                  ": it is not a regular file (a device, FIFO or socket)");
  auto too_large = [&] {
    return tx::Error(TX_ERR_INVALID_ARGUMENT, file + ": cannot read " + what + ": larger than " +
                                                  byte_size_text(max_bytes) + " (the limit)");
  };
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) throw too_large();
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  // At most one byte past the limit: a file that grows while it is read
  // (or a size fstat cannot tell) is still caught.
  const size_t read_cap = max_bytes == std::numeric_limits<size_t>::max() ? max_bytes : max_bytes + 1;
  std::string text;
  char buf[65536];
  while (text.size() < read_cap) {
    const size_t want = std::min(sizeof(buf), read_cap - text.size());
    const ssize_t n = ::read(fd, buf, want);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      throw tx::Error(TX_ERR_NOT_FOUND, file + ": cannot read " + what + ": " + std::strerror(err));
    }
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
  }
  if (text.size() > max_bytes) throw too_large();
  return text;
}

Config parse_config(const std::string& text, const std::string& origin) {
  return build_config(parse_param_text(text, origin), origin);
}

Config load_config(const std::string& file) {
  const std::string text = read_text_file(file, "experiment file", yaml_limits::text_bytes);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw tx::ParameterError(file + ": the experiment file is empty");
  return parse_config(text, file);
}

namespace {
// The shortest text that reads back as exactly `v`.
std::string exact_real(double v) {
  char buf[40];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof(buf), "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a real
  return s;
}

std::string yaml_string(const std::string& s) {
  ParamNode d;
  d.type = TX_NODE_SCALAR;
  d.scalar = s;
  return to_yaml_text(d);
}

std::string yaml_string_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + yaml_string(items[i]);
  return out + "]";
}

std::string absolute(const std::string& p) {
  if (p.empty()) return p;
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  return ec ? p : a.lexically_normal().string();
}
}  // namespace

namespace {

std::shared_ptr<ParamNode> scalar_node(const std::string& text) {
  auto n = std::make_shared<ParamNode>();
  n->type = TX_NODE_SCALAR;
  n->scalar = text;
  return n;
}

// `given` (a map or null) with every schema default of `plugin` it leaves out.
std::shared_ptr<ParamNode> with_defaults(const ParamNode* given, const PluginInfo* info) {
  auto m = std::make_shared<ParamNode>();
  m->type = TX_NODE_MAP;
  if (given && given->type == TX_NODE_MAP) *m = *given;
  if (!info) return m;
  for (const auto& d : info->params) {
    if (m->get(d.name) || d.required) continue;
    m->keys.push_back(d.name);
    m->items.push_back(parse_param_text(d.default_value.empty() ? "\"\"" : d.default_value, "default"));
  }
  return m;
}

// The place a path segment names under map `m`: "key", a map entry (added,
// as an empty map, when absent), or "key[i]", item i of the list at key
// (a plugin choice written in a list; NULL when there is no such item).
std::shared_ptr<const ParamNode>* slot_of(ParamNode& m, const std::string& part) {
  std::string key = part;
  size_t index = std::string::npos;
  if (const size_t open = part.find('['); open != std::string::npos && part.back() == ']') {
    key = part.substr(0, open);
    index = std::strtoull(part.c_str() + open + 1, nullptr, 10);
  }
  for (size_t i = 0; i < m.keys.size(); ++i) {
    if (m.keys[i] != key) continue;
    if (index == std::string::npos) return &m.items[i];
    if (m.items[i]->type != TX_NODE_LIST) return nullptr;
    auto list = std::make_shared<ParamNode>(*m.items[i]);
    m.items[i] = list;
    return index < list->items.size() ? &list->items[index] : nullptr;
  }
  if (index != std::string::npos) return nullptr;
  auto fresh = std::make_shared<ParamNode>();
  fresh->type = TX_NODE_MAP;
  m.keys.push_back(key);
  m.items.push_back(fresh);
  return &m.items.back();
}

// The node in `slot`, made a (mutable) map when it is not one.
ParamNode& as_map(std::shared_ptr<const ParamNode>& slot) {
  auto copy = std::make_shared<ParamNode>(*slot);
  if (copy->type != TX_NODE_MAP) {
    copy->type = TX_NODE_MAP;
    copy->keys.clear();
    copy->items.clear();
  }
  slot = copy;
  return *copy;
}

std::vector<std::string> split_dots(const std::string& path) {
  std::vector<std::string> out;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) out.push_back(part);
  return out;
}

// A top-level part's parameters with every default filled in, also those of
// the plugins it created from its parameters (a model's learners, their
// members, ...): each creation the composition recorded under the part's
// YAML path becomes {name, [file], params: given + defaults} at that path.
std::string resolved_params(const PluginChoice& part, const Runtime* runtime,
                            const std::vector<CreationRecord>& creations, const std::string& config_file) {
  const PluginInfo* info = runtime ? runtime->find(part.name) : nullptr;
  std::shared_ptr<ParamNode> root = with_defaults(part.params.get(), info);
  const std::string prefix = part.path + ".params.";
  std::vector<const CreationRecord*> nested;
  for (const auto& r : creations)
    if (r.instance.rfind(prefix, 0) == 0) nested.push_back(&r);
  // Parents before children.
  std::stable_sort(nested.begin(), nested.end(), [](const CreationRecord* a, const CreationRecord* b) {
    return a->instance.size() < b->instance.size();
  });
  for (const CreationRecord* r : nested) {
    const std::vector<std::string> keys = split_dots(r->instance.substr(prefix.size()));
    if (keys.empty()) continue;
    ParamNode* at = root.get();
    std::shared_ptr<const ParamNode>* slot = nullptr;
    for (size_t i = 0; i < keys.size(); ++i) {
      slot = slot_of(*at, keys[i]);
      if (!slot) break;
      if (i + 1 < keys.size()) at = &as_map(*slot);
    }
    if (!slot) continue;  // not where the record says: left as written
    auto choice = std::make_shared<ParamNode>();
    choice->type = TX_NODE_MAP;
    choice->keys.push_back("name");
    choice->items.push_back(scalar_node(r->plugin));
    if (const ParamNode* old = slot->get(); old && old->type == TX_NODE_MAP) {
      if (const ParamNode* f = old->get("file"); f && f->type == TX_NODE_SCALAR) {
        std::string file = f->scalar;
        if (!fs::path(file).is_absolute()) file = (fs::path(config_file).parent_path() / file).string();
        choice->keys.push_back("file");
        choice->items.push_back(scalar_node(absolute(file)));
      }
    }
    choice->keys.push_back("params");
    choice->items.push_back(with_defaults(r->params.get(), runtime ? runtime->find(r->plugin) : nullptr));
    *slot = choice;
  }
  return to_yaml_text(*root);
}

}  // namespace

std::string resolved_config_yaml(const Config& c, const Runtime* runtime) {
  std::ostringstream os;
  const std::vector<CreationRecord> creations =
      runtime ? runtime->default_session().creations() : std::vector<CreationRecord>{};
  auto params = [&](const PluginChoice& p) { return resolved_params(p, runtime, creations, c.file); };
  auto plugin = [&](const char* key, const PluginChoice& p, const char* indent) {
    os << indent << key << ":\n" << indent << "  name: " << yaml_string(p.name) << "\n";
    if (!p.file.empty()) os << indent << "  file: " << yaml_string(absolute(p.file)) << "\n";
    os << indent << "  params: " << params(p) << "\n";
  };
  auto list = [&](const std::vector<std::string>& v) {
    std::string out = "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + yaml_string(absolute(v[i]));
    return out + "]";
  };
  os << "name: " << yaml_string(c.name) << "\n";
  if (!c.description.empty()) os << "description: " << yaml_string(c.description) << "\n";
  if (!c.plugin_paths.empty() || !c.plugin_files.empty())
    os << "plugins:\n  paths: " << list(c.plugin_paths) << "\n  files: " << list(c.plugin_files) << "\n";
  plugin("env", c.env, "");
  os << "agent:\n  history: " << c.history << "\n";
  plugin("model", c.model, "  ");
  plugin("planner", c.planner, "  ");
  plugin("explorer", c.explorer, "  ");
  const auto& a = c.architecture;
  os << "architecture:\n  type: " << (a.type == ArchitectureType::rtmba ? "rtmba" : "sequential")
     << "\n  deterministic: " << (a.deterministic ? "true" : "false")
     << "\n  rollouts_per_step: " << a.rollouts_per_step
     << "\n  objective_rollouts: " << (a.share_objective_rollouts ? "shared" : "each") << "\n  planning_time: " << exact_real(a.planning_time)
     << "\n  action_rate_hz: " << exact_real(a.action_rate_hz) << "\n  planning_threads: " << a.planning_threads
     << "\n  planning_slice: " << exact_real(a.planning_slice) << "\n  cpus: " << a.cpus << "\n";
  const auto& x = c.experiment;
  os << "experiment:\n  trials: " << x.trials << "\n  episodes: " << x.episodes
     << "\n  max_steps: " << x.max_steps << "\n  seed: " << x.seed << "\n  output: " << yaml_string(x.output)
     << "\n  seed_experiences: " << (x.seed_experiences ? "true" : "false")
     << "\n  threshold: " << (std::isnan(x.threshold) ? std::string("null") : exact_real(x.threshold))
     << "\n  record_visits: " << (x.record_visits ? "true" : "false")
     << "\n  record_actions: " << yaml_string_list(x.record_actions)
     << (x.accuracy_every ? "\n  model_accuracy: {every: " + std::to_string(x.accuracy_every) +
                                ", samples: " + std::to_string(x.accuracy_samples) + "}"
                          : std::string("\n  model_accuracy: null"))
     << "\n  isolate: "
     << (x.isolate == Isolation::automatic ? "auto" : x.isolate == Isolation::isolated ? "true" : "false")
     << "\n  call_timeout: " << exact_real(x.call_timeout) << "\n";
  const auto& p = c.plot;
  os << "plot:\n  window: " << p.window << "\n  title: " << yaml_string(p.title) << "\n  heatmap: {x: "
     << yaml_string(p.heatmap_x) << ", y: " << yaml_string(p.heatmap_y) << ", episodes: " << p.heatmap_episodes
     << "}\n  book_figure: " << yaml_string(p.book_figure) << "\n  book_result: " << yaml_string(p.book_result)
     << "\n";
  // What was actually loaded, so the run can be repeated with the same
  // plugin builds (texplore ignores this block when it reads the file).
  if (!creations.empty()) {
    os << "provenance:\n  abi: \"" << TX_ABI_MAJOR << "." << TX_ABI_MINOR << "\"\n  plugins:\n";
    for (const auto& r : creations)
      os << "    - {instance: " << yaml_string(r.instance) << ", kind: " << kind_name(r.kind)
         << ", plugin: " << yaml_string(r.plugin) << ", version: " << yaml_string(r.version)
         << ", id: " << yaml_string(r.id) << ", library: " << yaml_string(r.library)
         << ", file: " << yaml_string(r.file) << "}\n";
  }
  return os.str();
}

}  // namespace texplore
