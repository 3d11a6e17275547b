#include "texplore/core/runtime.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/dll/shared_library.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "texplore/sdk/error.hpp"
#include "texplore/sdk/rng.hpp"

namespace fs = std::filesystem;

namespace texplore {

const char* kind_name(tx_kind kind) {
  switch (kind) {
    case TX_KIND_ENV: return "env";
    case TX_KIND_LEARNER: return "learner";
    case TX_KIND_MODEL: return "model";
    case TX_KIND_PLANNER: return "planner";
    case TX_KIND_EXPLORER: return "explorer";
  }
  return "unknown";
}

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

struct HostState;

// What tx_object::host_ref points at: keeps the library, the host services
// and the parameter tree alive for as long as the object lives.
struct ObjectRef {
  std::shared_ptr<Library> library;
  std::shared_ptr<HostState> host;
  std::shared_ptr<const ParamNode> params;
  const tx_factory* factory;
};

template <class T>
const T* strided_at(const T* base, uint32_t stride, uint32_t i) {
  return reinterpret_cast<const T*>(reinterpret_cast<const char*>(base) + size_t(stride) * i);
}

std::vector<tx::ParamDef> schema_from(const tx_factory* f) {
  std::vector<tx::ParamDef> out;
  for (uint32_t i = 0; i < f->num_params; ++i) {
    const tx_param_spec* p = strided_at(f->params, f->param_stride ? f->param_stride : sizeof(tx_param_spec), i);
    tx::ParamDef d;
    d.name = p->name ? p->name : "";
    d.type = p->type;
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

}  // namespace

struct Entry {
  std::shared_ptr<Library> library;
  const tx_factory* factory;
  PluginInfo info;
};

namespace {
struct HostState : std::enable_shared_from_this<HostState> {
  tx_host host{};
  LogSink log;
  LogLevel log_level = LogLevel::warning;
  std::atomic<bool> virtual_clock{false};
  std::atomic<uint64_t> virtual_now{0};
  std::chrono::steady_clock::time_point epoch = std::chrono::steady_clock::now();
  // The registry, shared with plugins that create objects through the host.
  std::mutex mutex;
  std::map<std::string, Entry> entries;

  uint64_t now() const {
    if (virtual_clock.load(std::memory_order_acquire)) return virtual_now.load(std::memory_order_acquire);
    return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                     std::chrono::steady_clock::now() - epoch)
                                     .count());
  }

  tx::Object create(tx_kind kind, const std::string& name, const CreateRequest& req,
                    const std::vector<std::string>& overrides);
};

void host_log(void* data, tx_log_level level, const char* source, const char* message) {
  auto* h = static_cast<HostState*>(data);
  const auto lvl = static_cast<LogLevel>(std::clamp<int>(level, 0, 3));
  if (lvl < h->log_level) return;
  if (h->log) h->log(lvl, source ? source : "", message ? message : "");
}
uint64_t host_now(void* data) { return static_cast<HostState*>(data)->now(); }
void host_rng_init(void*, uint64_t seed, uint64_t stream, tx_rng* out) { tx::rng_init(seed, stream, out); }

tx_status host_create_object(void* data, tx_kind kind, const char* name, const tx_create_args* args,
                             tx_object* out, tx_error* err) {
  auto* h = static_cast<HostState*>(data);
  return tx::detail::guarded(err, [&] {
    if (!name || !args || !out) throw tx::InvalidArgument("create_object: null argument");
    CreateRequest req;
    if (args->params) req.params = ParamNode::from(args->params)->shared_from_this();
    req.seed = args->seed;
    req.instance_name = args->instance_name ? args->instance_name : name;
    req.env = args->env;
    req.history_length = args->history_length;
    if (args->inputs) req.inputs = tx::features_from_c(args->inputs, args->num_inputs, args->input_stride);
    else req.inputs.resize(args->num_inputs);
    std::vector<std::string> overrides;
    for (uint32_t i = 0; i < args->num_overrides; ++i) overrides.emplace_back(args->overrides[i]);
    tx::Object obj = h->create(kind, name, req, overrides);
    *out = *obj.c();
    // Ownership moves to the caller's tx_object; disarm the local handle.
    const_cast<tx_object*>(obj.c())->instance = nullptr;
  });
}

void host_destroy_object(void*, tx_object* obj) {
  if (!obj || !obj->instance) return;
  auto* ref = static_cast<ObjectRef*>(obj->host_ref);
  using destroy_fn = void (*)(void*);
  // Every vtable starts with struct_size then destroy.
  const destroy_fn destroy = *reinterpret_cast<const destroy_fn*>(
      static_cast<const char*>(obj->vtable) + offsetof(tx_env_vtable, destroy));
  destroy(obj->instance);
  obj->instance = nullptr;
  delete ref;  // may unload the library: nothing of it runs after this
  obj->host_ref = nullptr;
}

tx_status host_copy_object(void*, const tx_object* src, tx_object* out, tx_error* err) {
  return tx::detail::guarded(err, [&] {
    if (!src || !src->instance || !out) throw tx::InvalidArgument("copy_object: null object");
    auto* ref = static_cast<const ObjectRef*>(src->host_ref);
    using copy_fn = tx_status (*)(const void*, void**, tx_error*);
    const copy_fn copy = *reinterpret_cast<const copy_fn*>(static_cast<const char*>(src->vtable) +
                                                           offsetof(tx_env_vtable, copy));
    void* inst = nullptr;
    tx_error e{};
    tx::check(copy(src->instance, &inst, &e), e, (std::string("copy of '") + ref->factory->name + "'").c_str());
    *out = *src;
    out->instance = inst;
    out->host_ref = new ObjectRef(*ref);
  });
}

tx::Object HostState::create(tx_kind kind, const std::string& name, const CreateRequest& req,
                             const std::vector<std::string>& overrides) {
  const std::string who = req.instance_name.empty() ? name : req.instance_name;
  Entry entry;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = entries.find(name);
    if (it == entries.end()) {
      std::string known;
      for (const auto& [n, e] : entries)
        if (e.info.kind == kind) known += (known.empty() ? "" : ", ") + n;
      std::string where = req.params ? req.params->location : "";
      throw tx::Error(TX_ERR_NOT_FOUND, (where.empty() ? "" : where + ": ") + who + ": unknown " +
                                            kind_name(kind) + " plugin '" + name + "' (known: " +
                                            (known.empty() ? "none" : known) + ")");
    }
    entry = it->second;
  }
  if (entry.info.kind != kind)
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, who + ": plugin '" + name + "' (" + entry.info.file +
                                                 ") is a " + kind_name(entry.info.kind) + ", not a " +
                                                 kind_name(kind));
  std::shared_ptr<const ParamNode> params = req.params;
  if (!params) params = parse_param_text(req.params_yaml, who + " parameters");
  params = apply_overrides(params, overrides, who);
  tx::validate_params(params_api(), params->c(), entry.info.params, name);

  std::vector<tx_feature_spec> inputs;
  for (const auto& f : req.inputs) {
    tx_feature_spec c{};
    c.struct_size = sizeof(c);
    c.name = f.name.c_str();
    c.min = f.min;
    c.max = f.max;
    c.is_integer = f.is_integer;
    inputs.push_back(c);
  }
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
  return tx::Object(&host, obj);
}

}  // namespace

struct Runtime::Impl {
  std::shared_ptr<HostState> state = std::make_shared<HostState>();
  std::vector<std::string> search_paths;
  std::vector<std::string> problems;
  std::map<std::string, std::shared_ptr<Library>> by_file;  // canonical path
};

Runtime::Runtime() : Runtime(Options{}) {}

Runtime::Runtime(Options options) : impl_(std::make_unique<Impl>()) {
  HostState& s = *impl_->state;
  s.log = options.log ? options.log : [](LogLevel level, const std::string& source, const std::string& msg) {
    static const char* names[] = {"debug", "info", "warning", "error"};
    std::cerr << "texplore: " << names[static_cast<int>(level)] << ": " << source << ": " << msg << "\n";
  };
  s.log_level = options.log_level;
  s.host.struct_size = sizeof(tx_host);
  s.host.abi_major = TX_ABI_MAJOR;
  s.host.abi_minor = TX_ABI_MINOR;
  s.host.host_data = &s;
  s.host.params = params_api();
  s.host.log = host_log;
  s.host.now_ns = host_now;
  s.host.rng_init = host_rng_init;
  s.host.create_object = host_create_object;
  s.host.copy_object = host_copy_object;
  s.host.destroy_object = host_destroy_object;

  if (options.use_default_paths) {
    add_search_path(builtin_plugin_dir());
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

void Runtime::add_search_path(const std::string& dir) {
  impl_->search_paths.push_back(dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;  // absent folders are fine on a search path
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      load_file(f.string());
    } catch (const std::exception& e) {
      impl_->problems.emplace_back(e.what());
      host_log(impl_->state.get(), TX_LOG_DEBUG, "loader", e.what());
    }
  }
}

void Runtime::load_file(const std::string& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw tx::Error(TX_ERR_NOT_FOUND, file + ": no such plugin file");
  const std::string canonical = fs::canonical(file, ec).string();
  if (impl_->by_file.count(canonical)) return;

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
    if (b != std::string::npos && end != std::string::npos && end > b) msg = msg.substr(b + tag.size(), end - b - tag.size());
    throw tx::Error(TX_ERR_ABI, file + ": cannot load: " + msg);
  }
  if (!lib.has(TX_ENTRY_SYMBOL))
    throw tx::Error(TX_ERR_ABI, file + ": not a texplore plugin: no '" TX_ENTRY_SYMBOL "' symbol");
  auto entry = lib.get<const tx_library*(const tx_host*, tx_error*)>(TX_ENTRY_SYMBOL);
  tx_error err{};
  const tx_library* desc = entry(&impl_->state->host, &err);
  if (!desc)
    throw tx::Error(TX_ERR_ABI, file + ": plugin refused to load: " +
                                    (err.text[0] ? std::string(err.text) : std::string("no reason given")));
  if (desc->struct_size < offsetof(tx_library, abi_minor) + sizeof(uint16_t))
    throw tx::Error(TX_ERR_ABI, file + ": malformed library descriptor");
  if (desc->abi_major != TX_ABI_MAJOR) {
    std::ostringstream os;
    os << file << ": incompatible plugin: built for texplore ABI " << desc->abi_major << "."
       << desc->abi_minor << ", this host has ABI " << TX_ABI_MAJOR << "." << TX_ABI_MINOR;
    throw tx::Error(TX_ERR_ABI, os.str());
  }
  if (desc->struct_size < offsetof(tx_library, factory_stride) + sizeof(uint32_t))
    throw tx::Error(TX_ERR_ABI, file + ": library descriptor too small for ABI 1.0");

  dl_lock.unlock();
  auto library = std::make_shared<Library>(canonical, std::move(lib), desc);
  std::vector<Entry> found;
  for (uint32_t i = 0; i < desc->num_factories; ++i) {
    const tx_factory* f = strided_at(desc->factories, desc->factory_stride ? desc->factory_stride : sizeof(tx_factory), i);
    if (f->struct_size < offsetof(tx_factory, create) + sizeof(f->create) || !f->name || !f->create || !f->vtable)
      throw tx::Error(TX_ERR_ABI, file + ": factory " + std::to_string(i) + " is malformed");
    if (f->kind < TX_KIND_ENV || f->kind > TX_KIND_EXPLORER)
      throw tx::Error(TX_ERR_ABI, file + ": factory '" + f->name + "' has unknown kind " + std::to_string(f->kind));
    PluginInfo info;
    info.kind = f->kind;
    info.name = f->name;
    info.version = f->version ? f->version : "";
    info.description = f->description ? f->description : "";
    info.file = canonical;
    info.library = desc->library_name ? desc->library_name : "";
    info.params = schema_from(f);
    found.push_back({library, f, std::move(info)});
  }
  {
    std::lock_guard<std::mutex> lock(impl_->state->mutex);
    for (const auto& e : found) {
      auto it = impl_->state->entries.find(e.info.name);
      if (it != impl_->state->entries.end())
        throw tx::Error(TX_ERR_INVALID_ARGUMENT, file + ": plugin '" + e.info.name +
                                                     "' is already provided by " + it->second.info.file);
    }
    for (auto& e : found) impl_->state->entries.emplace(e.info.name, e);
  }
  impl_->by_file.emplace(canonical, library);
}

std::vector<PluginInfo> Runtime::plugins() const {
  std::lock_guard<std::mutex> lock(impl_->state->mutex);
  std::vector<PluginInfo> out;
  for (const auto& [name, e] : impl_->state->entries) out.push_back(e.info);
  std::sort(out.begin(), out.end(), [](const PluginInfo& a, const PluginInfo& b) {
    return a.kind != b.kind ? a.kind < b.kind : a.name < b.name;
  });
  return out;
}

const PluginInfo* Runtime::find(const std::string& name) const {
  std::lock_guard<std::mutex> lock(impl_->state->mutex);
  auto it = impl_->state->entries.find(name);
  return it == impl_->state->entries.end() ? nullptr : &it->second.info;
}

std::vector<std::string> Runtime::problems() const { return impl_->problems; }
std::vector<std::string> Runtime::search_paths() const { return impl_->search_paths; }

tx::Object Runtime::create(tx_kind kind, const std::string& name, const CreateRequest& request) {
  return impl_->state->create(kind, name, request, {});
}

const tx_host* Runtime::host() const { return &impl_->state->host; }

void Runtime::use_virtual_clock(bool on) {
  impl_->state->virtual_now.store(impl_->state->now(), std::memory_order_release);
  impl_->state->virtual_clock.store(on, std::memory_order_release);
}
void Runtime::advance_virtual_clock(uint64_t ns) {
  impl_->state->virtual_now.fetch_add(ns, std::memory_order_acq_rel);
}
uint64_t Runtime::now_ns() const { return impl_->state->now(); }

}  // namespace texplore
