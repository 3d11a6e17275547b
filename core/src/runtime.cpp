#include "texplore/core/runtime.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/dll/shared_library.hpp>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "texplore/sdk/error.hpp"
#include "texplore/sdk/rng.hpp"
#include "texplore/sdk/spec.hpp"
#include "plugin_file_check.hpp"

#include <yaml-cpp/yaml.h>

namespace fs = std::filesystem;

namespace texplore {

const char* kind_name(tx_kind kind) { return tx::kind_name(kind); }

// Serialises loading and unloading across every Runtime in the process:
// concurrent trials each have a Runtime, and a library's static objects are
// built by its entry call and destroyed by dlclose. The dynamic loader's own
// lock orders these already; this mutex also makes that order visible to
// ThreadSanitizer.
std::mutex& dl_mutex() {
  static std::mutex m;
  return m;
}

// A loaded plugin library. Unloaded when the last shared_ptr goes: the
// registry's, or that of the last object created from it.
class Library {
 public:
  Library(std::string file, boost::dll::shared_library lib, const tx_library* desc)
      : file_(std::move(file)), lib_(std::move(lib)), desc_(desc) {}
  ~Library() {
    std::lock_guard<std::mutex> lock(dl_mutex());
    lib_.unload();
  }
  const std::string& file() const { return file_; }
  const tx_library* descriptor() const { return desc_; }

 private:
  std::string file_;
  boost::dll::shared_library lib_;
  const tx_library* desc_;
};

namespace {

#define TX_END_OF(type, field) (offsetof(type, field) + sizeof(((type*)0)->field))

template <class T>
const T* strided_at(const T* base, uint32_t stride, uint32_t i) {
  return reinterpret_cast<const T*>(reinterpret_cast<const char*>(base) + size_t(stride) * i);
}

// What each kind's vtable must offer: the ABI 1.0 size (every 1.0 member
// present) and the functions that may not be NULL.
struct VtableRule {
  size_t min_size;
  std::vector<std::pair<const char*, size_t>> required;  // name, offset
};

const VtableRule* vtable_rule(uint32_t kind) {
#define TX_REQ(type, fn) {#fn, offsetof(type, fn)}
  static const VtableRule env{TX_END_OF(tx_env_vtable, realtime_stop),
                              {TX_REQ(tx_env_vtable, destroy), TX_REQ(tx_env_vtable, copy),
                               TX_REQ(tx_env_vtable, spec), TX_REQ(tx_env_vtable, reset),
                               TX_REQ(tx_env_vtable, step), TX_REQ(tx_env_vtable, seed_experiences)}};
  static const VtableRule learner{TX_END_OF(tx_learner_vtable, predict_member),
                                  {TX_REQ(tx_learner_vtable, destroy), TX_REQ(tx_learner_vtable, copy),
                                   TX_REQ(tx_learner_vtable, update), TX_REQ(tx_learner_vtable, predict),
                                   TX_REQ(tx_learner_vtable, sample)}};
  static const VtableRule model{TX_END_OF(tx_model_vtable, distribution),
                                {TX_REQ(tx_model_vtable, destroy), TX_REQ(tx_model_vtable, copy),
                                 TX_REQ(tx_model_vtable, update), TX_REQ(tx_model_vtable, sample),
                                 TX_REQ(tx_model_vtable, stats)}};
  static const VtableRule planner{TX_END_OF(tx_planner_vtable, model_changed),
                                  {TX_REQ(tx_planner_vtable, destroy), TX_REQ(tx_planner_vtable, copy),
                                   TX_REQ(tx_planner_vtable, plan), TX_REQ(tx_planner_vtable, action_values)}};
  static const VtableRule explorer{TX_END_OF(tx_explorer_vtable, episode_end),
                                   {TX_REQ(tx_explorer_vtable, destroy), TX_REQ(tx_explorer_vtable, copy),
                                    TX_REQ(tx_explorer_vtable, choose)}};
#undef TX_REQ
  switch (kind) {
    case TX_KIND_ENV: return &env;
    case TX_KIND_LEARNER: return &learner;
    case TX_KIND_MODEL: return &model;
    case TX_KIND_PLANNER: return &planner;
    case TX_KIND_EXPLORER: return &explorer;
  }
  return nullptr;
}

// Empty when the vtable satisfies its kind's rule; else the one-line cause.
std::string vtable_problem(uint32_t kind, const void* vtable) {
  const VtableRule* rule = vtable_rule(kind);
  const uint32_t size = *static_cast<const uint32_t*>(vtable);
  if (size < rule->min_size)
    return "its " + std::string(kind_name(static_cast<tx_kind>(kind))) + " vtable is " + std::to_string(size) +
           " bytes, ABI 1.0 needs at least " + std::to_string(rule->min_size);
  for (const auto& [fn, offset] : rule->required) {
    void* const* slot = reinterpret_cast<void* const*>(static_cast<const char*>(vtable) + offset);
    if (*slot == nullptr) return "its vtable lacks the required function '" + std::string(fn) + "' (NULL)";
  }
  return "";
}

bool feature_known(const std::string& id) {
  static const char* known[] = {TX_FEATURE_ENV_REALTIME,       TX_FEATURE_LEARNER_ENSEMBLE,
                                TX_FEATURE_LEARNER_FEATURE_DROP, TX_FEATURE_MODEL_DISTRIBUTION,
                                TX_FEATURE_EXPLORER_PLANNING_BONUS, TX_FEATURE_EXPLORER_EPISODE_END,
                                TX_FEATURE_PLANNER_PLANNING_REWARD};
  for (const char* k : known)
    if (id == k) return true;
  return false;
}

std::vector<tx::ParamDef> schema_from(const tx_factory* f) {
  std::vector<tx::ParamDef> out;
  for (uint32_t i = 0; i < f->num_params; ++i) {
    const tx_param_spec* p = strided_at(f->params, f->param_stride ? f->param_stride : sizeof(tx_param_spec), i);
    tx::ParamDef d;
    d.name = p->name ? p->name : "";
    d.type = static_cast<tx_param_type>(p->type);
    d.required = p->default_value == nullptr;
    d.default_value = p->default_value ? p->default_value : "";
    d.description = p->description ? p->description : "";
    d.has_min = p->has_min;
    d.has_max = p->has_max;
    d.min = p->min;
    d.max = p->max;
    d.choices = p->choices ? p->choices : "";
    out.push_back(d);
  }
  return out;
}

struct Entry {
  std::shared_ptr<Library> library;
  const tx_factory* factory;
  PluginInfo info;
};

}  // namespace

// What every session of a Runtime shares: the loaded libraries and the
// plugins they offer. [any]: loading is serialised, lookups take a lock.
struct Registry {
  LogSink log;
  LogLevel log_level = LogLevel::warning;

  mutable std::mutex entries_mutex;
  std::map<std::string, Entry> entries;

  mutable std::mutex load_mutex;
  std::map<std::string, std::shared_ptr<Library>> by_file;  // canonical path
  std::vector<std::string> problems;
  std::vector<std::string> search_paths;
  std::vector<PackageInfo> packages;
  std::string builtin_dir;      // plugins from here are "built-in"
  std::string loading_package;  // the package whose plugins are being loaded

  void emit(LogLevel level, const std::string& source, const std::string& message) const {
    if (level < log_level || !log) return;
    log(level, source, message);
  }

  bool find(const std::string& name, Entry& out) const {
    std::lock_guard<std::mutex> lock(entries_mutex);
    auto it = entries.find(name);
    if (it == entries.end()) return false;
    out = it->second;
    return true;
  }

  void load_file(const std::string& file, const tx_host* host) {
    std::lock_guard<std::mutex> lock(load_mutex);
    load_file_locked(file, host);
  }

  void add_search_path(const std::string& dir, const tx_host* host) {
    std::lock_guard<std::mutex> lock(load_mutex);
    search_paths.push_back(dir);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return;  // absent folders are fine on a search path
    if (fs::exists(fs::path(dir) / kPackageManifest, ec)) {  // the folder is a package
      load_package_locked(dir, host);
      return;
    }
    load_folder_locked(dir, host);
    std::vector<fs::path> subfolders;  // a folder of packages
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_directory() && fs::exists(e.path() / kPackageManifest)) subfolders.push_back(e.path());
    std::sort(subfolders.begin(), subfolders.end());
    for (const auto& p : subfolders) load_package_locked(p.string(), host);
  }

  static constexpr const char* kPackageManifest = "texplore-package.yaml";

 private:
  // Every .so directly in `dir`; a file that does not load is a problem.
  void load_folder_locked(const std::string& dir, const tx_host* host) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      try {
        load_file_locked(f.string(), host);
      } catch (const std::exception& e) {
        problems.emplace_back(e.what());
        emit(LogLevel::debug, "loader", e.what());
      }
    }
  }

  // A package: its manifest, then its plugins/ folder, tagged with its name.
  // A broken manifest or a second package of the same name is a problem
  // (reported as a skipped file is), not an error.
  void load_package_locked(const std::string& root, const tx_host* host) {
    const fs::path manifest = fs::path(root) / kPackageManifest;
    PackageInfo info;
    try {
      info = read_manifest(manifest.string());
    } catch (const std::exception& e) {
      skip(e.what());
      return;
    }
    for (const auto& p : packages)
      if (p.name == info.name) {
        if (fs::equivalent(p.root, root)) return;  // the same folder, found twice
        skip(manifest.string() + ": package '" + info.name + "' is already provided by " + p.root + "; skipped");
        return;
      }
    std::error_code ec;
    info.root = fs::canonical(root, ec).string();
    if (info.root.empty()) info.root = root;
    if (fs::is_directory(fs::path(root) / "experiments", ec)) info.experiments = (fs::path(info.root) / "experiments").string();
    if (fs::is_directory(fs::path(root) / "docs", ec)) info.docs = (fs::path(info.root) / "docs").string();
    packages.push_back(info);
    loading_package = info.name;
    if (fs::is_directory(fs::path(root) / "plugins", ec)) load_folder_locked((fs::path(root) / "plugins").string(), host);
    loading_package.clear();
  }

  static PackageInfo read_manifest(const std::string& file) {
    YAML::Node doc;
    try {
      doc = YAML::LoadFile(file);
    } catch (const YAML::Exception& e) {
      throw tx::Error(TX_ERR_PARAMETER, file + ":" + std::to_string(e.mark.line + 1) + ":" +
                                            std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
    }
    auto where = [&](const YAML::Node& n) {
      const YAML::Mark m = n.Mark();
      return file + (m.line >= 0 ? ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) : "");
    };
    if (!doc.IsMap())
      throw tx::Error(TX_ERR_PARAMETER, where(doc) + ": a package manifest is a map (name, version, description)");
    PackageInfo info;
    for (const auto& kv : doc) {
      const std::string key = kv.first.as<std::string>();
      if (key != "name" && key != "version" && key != "description")
        throw tx::Error(TX_ERR_PARAMETER, where(kv.first) + ": unknown key '" + key +
                                              "' (expected one of: name, version, description)");
      if (!kv.second.IsScalar())
        throw tx::Error(TX_ERR_PARAMETER, where(kv.second) + ": " + key + ": expected a string");
      (key == "name" ? info.name : key == "version" ? info.version : info.description) = kv.second.as<std::string>();
    }
    const bool good_name = !info.name.empty() && std::all_of(info.name.begin(), info.name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!good_name)
      throw tx::Error(TX_ERR_PARAMETER, file + ": name: expected a package name of letters, digits, '_', '-' and '.', got '" +
                                            info.name + "'");
    if (info.version.empty()) throw tx::Error(TX_ERR_PARAMETER, file + ": missing required key 'version'");
    return info;
  }

 public:

 private:
  void skip(const std::string& why) {
    problems.push_back(why);
    emit(LogLevel::warning, "loader", why);
  }

  void load_file_locked(const std::string& file, const tx_host* host) {
    std::error_code ec;
    if (!fs::exists(file, ec)) throw tx::Error(TX_ERR_NOT_FOUND, file + ": no such plugin file");
    const std::string canonical = fs::canonical(file, ec).string();
    if (by_file.count(canonical)) return;
    if (const std::string problem = detail::plugin_file_problem(canonical); !problem.empty())
      throw tx::Error(TX_ERR_ABI, file + ": not a valid plugin library: " + problem);

    std::unique_lock<std::mutex> dl_lock(dl_mutex());
    boost::dll::shared_library lib;
    try {
      lib.load(boost::dll::fs::path(canonical),
               boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
    } catch (const std::exception& e) {
      // Boost.DLL wraps dlerror()'s text: "...load() failed (dlerror system
      // message: TEXT): <errno text>". Surface TEXT verbatim, without the
      // unrelated errno text.
      std::string msg = e.what();
      const std::string tag = "dlerror system message: ";
      const auto b = msg.find(tag);
      const auto end = msg.rfind("):");
      if (b != std::string::npos && end != std::string::npos && end > b)
        msg = msg.substr(b + tag.size(), end - b - tag.size());
      throw tx::Error(TX_ERR_ABI, file + ": cannot load: " + msg);
    }
    if (!lib.has(TX_ENTRY_SYMBOL))
      throw tx::Error(TX_ERR_ABI, file + ": not a texplore plugin: no '" TX_ENTRY_SYMBOL "' symbol");
    auto entry = lib.get<const tx_library*(const tx_host*, tx_error*)>(TX_ENTRY_SYMBOL);
    tx_error err{};
    const tx_library* desc = entry(host, &err);
    if (!desc)
      throw tx::Error(TX_ERR_ABI, file + ": plugin refused to load: " +
                                      (err.text[0] ? std::string(err.text) : std::string("no reason given")));
    if (desc->struct_size < TX_END_OF(tx_library, abi_minor))
      throw tx::Error(TX_ERR_ABI, file + ": malformed library descriptor");
    if (desc->abi_major != TX_ABI_MAJOR) {
      std::ostringstream os;
      os << file << ": incompatible plugin: built for texplore ABI " << desc->abi_major << "."
         << desc->abi_minor << ", this host has ABI " << TX_ABI_MAJOR << "." << TX_ABI_MINOR;
      throw tx::Error(TX_ERR_ABI, os.str());
    }
    if (desc->struct_size < TX_END_OF(tx_library, factory_stride))
      throw tx::Error(TX_ERR_ABI, file + ": library descriptor too small for ABI 1.0");

    dl_lock.unlock();
    auto library = std::make_shared<Library>(canonical, std::move(lib), desc);
    std::vector<Entry> found;
    for (uint32_t i = 0; i < desc->num_factories; ++i) {
      const tx_factory* f =
          strided_at(desc->factories, desc->factory_stride ? desc->factory_stride : sizeof(tx_factory), i);
      if (f->struct_size < TX_END_OF(tx_factory, create) || !f->name || !f->create || !f->vtable)
        throw tx::Error(TX_ERR_ABI, file + ": factory " + std::to_string(i) + " is malformed");
      const std::string name = f->name;
      if (!vtable_rule(f->kind)) {
        skip(file + ": plugin '" + name + "' has kind " + std::to_string(f->kind) +
             ", unknown to this host (ABI " + std::to_string(TX_ABI_MAJOR) + "." + std::to_string(TX_ABI_MINOR) +
             "); skipped");
        continue;
      }
      const std::string problem = vtable_problem(f->kind, f->vtable);
      if (!problem.empty()) throw tx::Error(TX_ERR_ABI, file + ": plugin '" + name + "': " + problem);
      PluginInfo info;
      info.kind = static_cast<tx_kind>(f->kind);
      info.name = name;
      info.version = f->version ? f->version : "";
      info.description = f->description ? f->description : "";
      info.file = canonical;
      info.library = desc->library_name ? desc->library_name : "";
      info.params = schema_from(f);
      info.abi_major = desc->abi_major;
      info.abi_minor = desc->abi_minor;
      info.package = !loading_package.empty() ? loading_package
                     : (!builtin_dir.empty() && fs::path(canonical).parent_path() == fs::path(builtin_dir))
                         ? "built-in"
                         : "";
      if (TX_HAS_FIELD(f, tx_factory, id) && f->id) info.id = f->id;
      if (TX_HAS_FIELD(f, tx_factory, features) && f->features) {
        for (uint32_t k = 0; k < f->num_features; ++k) {
          if (!f->features[k]) continue;
          const std::string id = f->features[k];
          if (id.rfind("org.texplore.", 0) == 0 && !feature_known(id)) {
            skip(file + ": plugin '" + name + "' declares feature '" + id +
                 "', unknown to this host; ignored");
            continue;
          }
          info.features.push_back(id);
        }
      }
      found.push_back({library, f, std::move(info)});
    }
    {
      std::lock_guard<std::mutex> lock(entries_mutex);
      for (size_t i = 0; i < found.size(); ++i) {
        const std::string& name = found[i].info.name;
        auto it = entries.find(name);
        if (it != entries.end())
          throw tx::Error(TX_ERR_INVALID_ARGUMENT,
                          file + ": plugin '" + name + "' is already provided by " + it->second.info.file);
        for (size_t j = 0; j < i; ++j)
          if (found[j].info.name == name)
            throw tx::Error(TX_ERR_INVALID_ARGUMENT, file + ": offers plugin '" + name + "' twice");
      }
      for (auto& e : found) entries.emplace(e.info.name, e);
    }
    by_file.emplace(canonical, library);
  }
};

namespace {

// What tx_object::host_ref points at: keeps the library, the session's host
// services and the parameter tree alive for as long as the object lives.
struct ObjectRef {
  std::shared_ptr<Library> library;
  std::shared_ptr<Session::State> session;
  std::shared_ptr<const ParamNode> params;
  const tx_factory* factory;
};

}  // namespace

struct Session::State : std::enable_shared_from_this<Session::State> {
  tx_host host{};
  std::shared_ptr<Registry> registry;
  std::atomic<bool> virtual_clock{false};
  std::atomic<uint64_t> virtual_now{0};
  std::chrono::steady_clock::time_point epoch = std::chrono::steady_clock::now();
  mutable std::mutex records_mutex;
  std::vector<CreationRecord> records;  // the first creation of each instance path

  uint64_t now() const {
    if (virtual_clock.load(std::memory_order_acquire)) return virtual_now.load(std::memory_order_acquire);
    return static_cast<uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - epoch).count());
  }

  tx::Object create(tx_kind kind, const std::string& name, const CreateRequest& req,
                    const std::vector<std::string>& overrides);
  void record(CreationRecord r) {
    std::lock_guard<std::mutex> lock(records_mutex);
    for (const auto& existing : records)
      if (existing.instance == r.instance) return;
    records.push_back(std::move(r));
  }
};

namespace {

using State = Session::State;

void host_log(void* data, tx_log_level level, const char* source, const char* message) {
  auto* s = static_cast<State*>(data);
  const auto lvl = static_cast<LogLevel>(std::clamp<int>(level, 0, 3));
  s->registry->emit(lvl, source ? source : "", message ? message : "");
}
uint64_t host_now(void* data) { return static_cast<State*>(data)->now(); }
void host_rng_init(void*, uint64_t seed, uint64_t stream, tx_rng* out) { tx::rng_init(seed, stream, out); }

tx_status host_create_object(void* data, tx_kind kind, const char* name, const tx_create_args* args,
                             tx_object* out, tx_error* err) {
  auto* s = static_cast<State*>(data);
  return tx::detail::guarded(err, [&] {
    if (!name || !args || !out) throw tx::InvalidArgument("create_object: null argument");
    if (!TX_HAS_FIELD(args, tx_create_args, num_overrides))
      throw tx::Error(TX_ERR_ABI, "create_object: tx_create_args is too small for ABI 1.0");
    CreateRequest req;
    if (args->params) req.params = ParamNode::from(args->params)->shared_from_this();
    req.seed = args->seed;
    req.instance_name = args->instance_name ? args->instance_name : name;
    req.env = args->env;
    req.history_length = args->history_length;
    if (args->inputs) req.inputs = tx::features_from_c(args->inputs, args->num_inputs, args->input_stride);
    else req.inputs.resize(args->num_inputs);
    std::vector<std::string> overrides;
    for (uint32_t i = 0; i < args->num_overrides; ++i)
      if (args->overrides && args->overrides[i]) overrides.emplace_back(args->overrides[i]);
    tx::Object obj = s->create(kind, name, req, overrides);
    *out = *obj.c();
    // Ownership moves to the caller's tx_object; disarm the local handle.
    const_cast<tx_object*>(obj.c())->instance = nullptr;
  });
}

const tx_object_header* header_of(const tx_object* obj) {
  return static_cast<const tx_object_header*>(obj->vtable);
}

void host_destroy_object(void*, tx_object* obj) {
  if (!obj || !obj->instance) return;
  auto* ref = static_cast<ObjectRef*>(obj->host_ref);
  header_of(obj)->destroy(obj->instance);
  obj->instance = nullptr;
  delete ref;  // may unload the library: nothing of it runs after this
  obj->host_ref = nullptr;
}

tx_status host_copy_object(void*, const tx_object* src, tx_object* out, tx_error* err) {
  return tx::detail::guarded(err, [&] {
    if (!src || !src->instance || !out) throw tx::InvalidArgument("copy_object: null object");
    auto* ref = static_cast<const ObjectRef*>(src->host_ref);
    // The host's own views (a model view, an objective's explorer view) live
    // for one call and belong to no library.
    if (!ref) throw tx::Error(TX_ERR_UNSUPPORTED, "copy_object: a view the host made for one call cannot be copied");
    void* inst = nullptr;
    tx_error e{};
    tx::check(header_of(src)->copy(src->instance, &inst, &e), e,
              (std::string("copy of '") + ref->factory->name + "'").c_str());
    if (!inst) throw tx::Error(TX_ERR_INTERNAL, std::string("copy of '") + ref->factory->name + "' gave no object");
    *out = *src;
    out->instance = inst;
    out->host_ref = new ObjectRef(*ref);
  });
}

const tx_factory* host_find_factory(void* data, const char* name) {
  if (!name) return nullptr;
  Entry e;
  return static_cast<State*>(data)->registry->find(name, e) ? e.factory : nullptr;
}

tx_status host_load_file(void* data, const char* path, tx_error* err) {
  auto* s = static_cast<State*>(data);
  return tx::detail::guarded(err, [&] {
    if (!path || !*path) throw tx::InvalidArgument("load_file: no path given");
    s->registry->load_file(path, &s->host);
  });
}

const void* host_get_extension(const void*, const char* id) {
  static const tx_host_plugins_ext plugins{sizeof(tx_host_plugins_ext), host_find_factory};
  static const tx_host_loader_ext loader{sizeof(tx_host_loader_ext), host_load_file};
  if (!id) return nullptr;
  if (std::string(id) == TX_HOST_EXT_PLUGINS) return &plugins;
  if (std::string(id) == TX_HOST_EXT_LOADER) return &loader;
  return nullptr;
}

std::shared_ptr<State> make_state(std::shared_ptr<Registry> registry) {
  auto s = std::make_shared<State>();
  s->registry = std::move(registry);
  s->host.struct_size = sizeof(tx_host);
  s->host.abi_major = TX_ABI_MAJOR;
  s->host.abi_minor = TX_ABI_MINOR;
  s->host.host_data = s.get();
  s->host.params = params_api();
  s->host.log = host_log;
  s->host.now_ns = host_now;
  s->host.rng_init = host_rng_init;
  s->host.create_object = host_create_object;
  s->host.copy_object = host_copy_object;
  s->host.destroy_object = host_destroy_object;
  s->host.get_extension = host_get_extension;
  return s;
}

}  // namespace

tx::Object Session::State::create(tx_kind kind, const std::string& name, const CreateRequest& req,
                                  const std::vector<std::string>& overrides) {
  const std::string who = req.instance_name.empty() ? name : req.instance_name;
  Entry entry;
  if (!registry->find(name, entry)) {
    std::string known;
    {
      std::lock_guard<std::mutex> lock(registry->entries_mutex);
      for (const auto& [n, e] : registry->entries)
        if (e.info.kind == kind) known += (known.empty() ? "" : ", ") + n;
    }
    const std::string where = req.params ? req.params->location : "";
    throw tx::Error(TX_ERR_NOT_FOUND, (where.empty() ? "" : where + ": ") + who + ": unknown " + kind_name(kind) +
                                          " plugin '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
  }
  if (entry.info.kind != kind)
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, who + ": plugin '" + name + "' (" + entry.info.file + ") is a " +
                                                 kind_name(entry.info.kind) + ", not a " + kind_name(kind));
  std::shared_ptr<const ParamNode> params = req.params;
  if (!params && req.params_yaml.empty()) {
    // No parameters given: an empty map that still knows where it belongs.
    auto empty = std::make_shared<ParamNode>();
    empty->type = TX_NODE_MAP;
    empty->location = who + " parameters";
    empty->path = who + ".params";
    params = empty;
  } else if (!params) {
    params = parse_param_text(req.params_yaml, who + " parameters");
  }
  const std::shared_ptr<const ParamNode> given = params;
  params = apply_overrides(params, overrides, who);
  tx::validate_params(params_api(), params->c(), entry.info.params, name);

  const std::vector<tx_feature_spec> inputs = tx::features_to_c(req.inputs);
  tx_create_args args{};
  args.struct_size = sizeof(args);
  args.host = &host;
  args.params = params->c();
  args.seed = req.seed;
  args.instance_name = who.c_str();
  args.env = req.env;
  args.history_length = req.history_length;
  args.num_inputs = static_cast<uint32_t>(inputs.size());
  args.inputs = inputs.data();
  args.input_stride = sizeof(tx_feature_spec);
  void* instance = nullptr;
  tx_error err{};
  const tx_status st = entry.factory->create(&args, &instance, &err);
  if (st != TX_OK || !instance) {
    std::string msg = err.text[0] ? err.text : "create failed without a message";
    // Parameter errors already say file:line: path; others get the context.
    if (st != TX_ERR_PARAMETER)
      msg = who + ": " + kind_name(kind) + " '" + name + "' (" + entry.info.file + "): create failed: " + msg;
    throw tx::Error(st == TX_OK ? TX_ERR_INTERNAL : st, msg);
  }
  tx_object obj{};
  obj.struct_size = sizeof(obj);
  obj.kind = kind;
  obj.vtable = entry.factory->vtable;
  obj.instance = instance;
  obj.host_ref = new ObjectRef{entry.library, shared_from_this(), params, entry.factory};
  record({who, kind, name, entry.info.version, entry.info.id, entry.info.library, entry.info.file, given});
  return tx::Object(&host, obj);
}

Session::Session(std::shared_ptr<State> state) : state_(std::move(state)) {}
Session::~Session() = default;

tx::Object Session::create(tx_kind kind, const std::string& name, const CreateRequest& request) {
  return state_->create(kind, name, request, {});
}
const tx_host* Session::host() const { return &state_->host; }
void Session::use_virtual_clock(bool on) {
  state_->virtual_now.store(state_->now(), std::memory_order_release);
  state_->virtual_clock.store(on, std::memory_order_release);
}
void Session::advance_virtual_clock(uint64_t ns) { state_->virtual_now.fetch_add(ns, std::memory_order_acq_rel); }
uint64_t Session::now_ns() const { return state_->now(); }
std::vector<CreationRecord> Session::creations() const {
  std::lock_guard<std::mutex> lock(state_->records_mutex);
  return state_->records;
}

struct Runtime::Impl {
  std::shared_ptr<Registry> registry = std::make_shared<Registry>();
  std::unique_ptr<Session> session;
};

Runtime::Runtime() : Runtime(Options{}) {}

Runtime::Runtime(Options options) : impl_(std::make_unique<Impl>()) {
  Registry& r = *impl_->registry;
  r.log = options.log ? options.log : [](LogLevel level, const std::string& source, const std::string& msg) {
    static const char* names[] = {"debug", "info", "warning", "error"};
    std::cerr << "texplore: " << names[static_cast<int>(level)] << ": " << source << ": " << msg << "\n";
  };
  r.log_level = options.log_level;
  impl_->session.reset(new Session(make_state(impl_->registry)));

  if (options.use_default_paths) {
    std::error_code ec;
    r.builtin_dir = fs::weakly_canonical(builtin_plugin_dir(), ec).string();
    add_search_path(builtin_plugin_dir());
    // Packages installed next to the host (texplore_add_package's default).
    add_search_path((fs::path(builtin_plugin_dir()).parent_path() / "packages").string());
    if (const char* env = std::getenv("TEXPLORE_PLUGIN_PATH")) {
      std::stringstream ss(env);
      std::string dir;
      while (std::getline(ss, dir, ':'))
        if (!dir.empty()) add_search_path(dir);
    }
  }
  for (const auto& d : options.extra_paths) add_search_path(d);
  for (const auto& f : options.plugin_files) load_file(f);
}

Runtime::~Runtime() = default;

std::string Runtime::builtin_plugin_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "lib/texplore/plugins";
  return (exe.parent_path().parent_path() / "lib" / "texplore" / "plugins").lexically_normal().string();
}

void Runtime::add_search_path(const std::string& dir) { impl_->registry->add_search_path(dir, host()); }

void Runtime::load_file(const std::string& file) { impl_->registry->load_file(file, host()); }

std::vector<PluginInfo> Runtime::plugins() const {
  std::lock_guard<std::mutex> lock(impl_->registry->entries_mutex);
  std::vector<PluginInfo> out;
  for (const auto& [name, e] : impl_->registry->entries) out.push_back(e.info);
  std::sort(out.begin(), out.end(), [](const PluginInfo& a, const PluginInfo& b) {
    return a.kind != b.kind ? a.kind < b.kind : a.name < b.name;
  });
  return out;
}

const PluginInfo* Runtime::find(const std::string& name) const {
  // Entries are never removed, so the pointer stays valid.
  std::lock_guard<std::mutex> lock(impl_->registry->entries_mutex);
  auto it = impl_->registry->entries.find(name);
  return it == impl_->registry->entries.end() ? nullptr : &it->second.info;
}

std::vector<std::string> Runtime::problems() const {
  std::lock_guard<std::mutex> lock(impl_->registry->load_mutex);
  return impl_->registry->problems;
}
std::vector<PackageInfo> Runtime::packages() const {
  std::lock_guard<std::mutex> lock(impl_->registry->load_mutex);
  std::vector<PackageInfo> out = impl_->registry->packages;
  std::sort(out.begin(), out.end(), [](const PackageInfo& a, const PackageInfo& b) { return a.name < b.name; });
  return out;
}

std::vector<std::string> Runtime::search_paths() const {
  std::lock_guard<std::mutex> lock(impl_->registry->load_mutex);
  return impl_->registry->search_paths;
}

tx::Object Runtime::create(tx_kind kind, const std::string& name, const CreateRequest& request) {
  return impl_->session->create(kind, name, request);
}

const tx_host* Runtime::host() const { return impl_->session->host(); }

std::unique_ptr<Session> Runtime::new_session() {
  return std::unique_ptr<Session>(new Session(make_state(impl_->registry)));
}
Session& Runtime::default_session() { return *impl_->session; }
const Session& Runtime::default_session() const { return *impl_->session; }

void Runtime::use_virtual_clock(bool on) { impl_->session->use_virtual_clock(on); }
void Runtime::advance_virtual_clock(uint64_t ns) { impl_->session->advance_virtual_clock(ns); }
uint64_t Runtime::now_ns() const { return impl_->session->now_ns(); }

}  // namespace texplore
