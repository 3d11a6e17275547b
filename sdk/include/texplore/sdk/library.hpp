// The library descriptor a plugin library hands the host, and the macro that
// exports it:
//   TEXPLORE_EXPORT_PLUGINS(MyEnv)              // library named after MyEnv's info().name
//   TEXPLORE_PLUGIN("my_plugins", MyEnv, MyLearner)   // several classes, a library name
// Each class derives from one of tx::Env, Learner, Model, Planner, Explorer,
// has a constructor taking `const tx::Context&`, and a `static tx::Info info()`.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "texplore/abi.h"
#include "texplore/sdk/adapters.hpp"
#include "texplore/sdk/context.hpp"
#include "texplore/sdk/error.hpp"

namespace tx {
namespace detail {

// Owns the descriptor and everything it points into.
class LibraryStore {
 public:
  struct Entry {
    Info info;
    tx_kind kind;
    const void* vtable;
    tx_status (*create)(const tx_create_args*, void**, tx_error*);
    std::vector<std::string> features;
    std::vector<tx_param_spec> params{};
    std::vector<const char*> feature_ptrs{};
  };
  LibraryStore(const char* name, std::vector<Entry> entries)
      : name_(name), entries_(std::move(entries)) {
    for (auto& e : entries_) {
      if (e.info.name.empty()) throw Error(TX_ERR_INTERNAL, "plugin bug: a class's info() has no name");
      if (e.info.id.empty()) e.info.id = default_id(e.kind, e.info.name);
      for (const auto& p : e.info.params) {
        const std::string problem = p.width_problem();
        if (!problem.empty()) throw Error(TX_ERR_INTERNAL, "plugin bug: " + e.info.name + ": " + problem);
        tx_param_spec c{};
        c.struct_size = sizeof(c);
        c.name = p.name.c_str();
        c.type = p.type;
        c.default_value = p.required ? nullptr : p.default_value.c_str();
        c.description = p.description.c_str();
        c.has_min = p.has_min;
        c.has_max = p.has_max;
        c.min = p.min;
        c.max = p.max;
        c.choices = p.choices.empty() ? nullptr : p.choices.c_str();
        e.params.push_back(c);
      }
      for (const auto& f : e.features) e.feature_ptrs.push_back(f.c_str());
      tx_factory f{};
      f.struct_size = sizeof(f);
      f.kind = e.kind;
      f.name = e.info.name.c_str();
      f.version = e.info.version.c_str();
      f.description = e.info.description.c_str();
      f.num_params = static_cast<uint32_t>(e.params.size());
      f.params = e.params.data();
      f.param_stride = sizeof(tx_param_spec);
      f.vtable = e.vtable;
      f.create = e.create;
      f.id = e.info.id.empty() ? nullptr : e.info.id.c_str();
      f.num_features = static_cast<uint32_t>(e.feature_ptrs.size());
      f.features = e.feature_ptrs.data();
      factories_.push_back(f);
    }
    lib_.struct_size = sizeof(lib_);
    lib_.abi_major = TX_ABI_MAJOR;
    lib_.abi_minor = TX_ABI_MINOR;
    lib_.library_name = name_.c_str();
    lib_.num_factories = static_cast<uint32_t>(factories_.size());
    lib_.factories = factories_.data();
    lib_.factory_stride = sizeof(tx_factory);
  }
  LibraryStore(const LibraryStore&) = delete;
  LibraryStore& operator=(const LibraryStore&) = delete;
  const tx_library* c() const { return &lib_; }

 private:
  static std::string default_id(tx_kind kind, const std::string& name) {
#ifdef TEXPLORE_PLUGIN_ID_PREFIX
    return std::string(TEXPLORE_PLUGIN_ID_PREFIX) + "." + kind_name(kind) + "." + name;
#else
    (void)kind;
    (void)name;
    return "";
#endif
  }
  std::string name_;
  std::vector<Entry> entries_;
  std::vector<tx_factory> factories_;
  tx_library lib_{};
};

template <class T>
LibraryStore::Entry entry_of() {
  const Info info = T::info();
  return {info, kind_of<T>(), vtable_of<T>(), &create<T>, features_of<T>(info)};
}

// The version check that runs before any other plugin code (abi.h).
inline bool host_compatible(const tx_host* host, const char* library_name, tx_error* err) noexcept {
  if (!host || host->struct_size < offsetof(tx_host, abi_minor) + sizeof(uint16_t)) {
    write_error(err, "no host description given");
    return false;
  }
  if (host->abi_major != TX_ABI_MAJOR) {
    char msg[256];
    std::snprintf(msg, sizeof(msg), "plugin library '%s' was built for texplore ABI %d.%d, host has %d.%d",
                  library_name ? library_name : "?", TX_ABI_MAJOR, TX_ABI_MINOR, host->abi_major,
                  host->abi_minor);
    write_error(err, msg);
    return false;
  }
  return true;
}

template <class... Ts>
const tx_library* library_entry(const char* library_name, const tx_host* host,
                                tx_error* err) noexcept {
  if (!host_compatible(host, library_name, err)) return nullptr;
  try {
    static const LibraryStore store(library_name, {entry_of<Ts>()...});
    return store.c();
  } catch (const std::exception& e) {
    write_error(err, e.what());
    return nullptr;
  }
}

template <class First, class... Rest>
const tx_library* library_entry_named_by_first(const tx_host* host, tx_error* err) noexcept {
  if (!host_compatible(host, nullptr, err)) return nullptr;
  try {
    static const std::string name = name_of<First>();
    return library_entry<First, Rest...>(name.c_str(), host, err);
  } catch (const std::exception& e) {
    write_error(err, e.what());
    return nullptr;
  }
}

}  // namespace detail
}  // namespace tx

// Exports the classes; the library takes the first class's plugin name, so
// a one-plugin library states its name once (in info()).
#define TEXPLORE_EXPORT_PLUGINS(...)                                                  \
  extern "C" TX_EXPORT const tx_library* texplore_plugin_entry(const tx_host* host,   \
                                                               tx_error* err) {       \
    return ::tx::detail::library_entry_named_by_first<__VA_ARGS__>(host, err);        \
  }

// Exports the classes as the library LIBRARY_NAME.
#define TEXPLORE_PLUGIN(LIBRARY_NAME, ...)                                            \
  extern "C" TX_EXPORT const tx_library* texplore_plugin_entry(const tx_host* host,   \
                                                               tx_error* err) {       \
    return ::tx::detail::library_entry<__VA_ARGS__>(LIBRARY_NAME, host, err);         \
  }
