// The host side of the ABI: finds plugin libraries, checks their ABI version,
// keeps a registry of every plugin found, implements the host services, and
// creates objects with validated parameters. Tests and the conformance suites
// use it exactly as the `texplore` executable does.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "texplore/abi.h"
#include "texplore/core/param_tree.hpp"
#include "texplore/sdk/handles.hpp"
#include "texplore/sdk/params.hpp"
#include "texplore/sdk/spec.hpp"

namespace texplore {

class Library;

struct PluginInfo {
  tx_kind kind{};
  std::string name;
  std::string version;
  std::string description;
  std::string file;     // the .so it came from
  std::string library;  // the library's own name
  std::vector<tx::ParamDef> params;
  std::string id;                     // stable reverse-DNS id ("" from a 1.0 plugin)
  std::vector<std::string> features;  // feature ids it declares (1.1)
  uint16_t abi_major = 0, abi_minor = 0;  // the ABI its library was built for
  std::string package;  // the package it came from ("" = none, "built-in" = the built-in folder)
};

// A drop-in package (docs/plugin-guide.md): a folder holding
// texplore-package.yaml (name, version, description), its plugins under
// plugins/, its experiment files under experiments/ and its docs under docs/.
// The host finds one on any plugin search folder that is a package, or holds
// packages as subfolders (<prefix>/lib/texplore/packages, where
// texplore_add_package installs them, is searched by default).
struct PackageInfo {
  std::string name, version, description;
  std::string root;         // the folder of texplore-package.yaml
  std::string experiments;  // root/experiments, "" when it has none
  std::string docs;         // root/docs, "" when it has none
};

const char* kind_name(tx_kind kind);  // "env", "learner", ...

// What to create. Parameters come either as a parsed tree (from a YAML
// experiment file, with its locations) or as YAML text (tests, tools).
struct CreateRequest {
  std::shared_ptr<const ParamNode> params;  // wins over params_yaml
  std::string params_yaml;                  // "" means {}
  uint64_t seed = 0;
  std::string instance_name;
  const tx_env_spec* env = nullptr;  // models, planners, explorers
  uint32_t history_length = 0;
  std::vector<tx::Feature> inputs;  // learners
};

enum class LogLevel { debug = 0, info = 1, warning = 2, error = 3 };
using LogSink = std::function<void(LogLevel, const std::string& source, const std::string& message)>;

// One object a session created (directly or for another plugin), with what
// is needed to repeat it exactly.
struct CreationRecord {
  std::string instance;  // the YAML path of its choice, e.g. "agent.model.params.learner"
  tx_kind kind{};
  std::string plugin, version, id, library, file;
  std::shared_ptr<const ParamNode> params;  // as given (before schema defaults)
};

// A set of objects that share host services, above all one clock. Every
// trial runs in a session of its own, so concurrent trials in deterministic
// mode each advance their own virtual clock, while the libraries are loaded
// once per Runtime. [any] unless stated.
class Session {
 public:
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // As Runtime::create, for an object of this session.
  tx::Object create(tx_kind kind, const std::string& name, const CreateRequest& request);
  // The host services handed to this session's objects.
  const tx_host* host() const;
  // Deterministic mode: now_ns() returns a virtual clock the runner advances.
  void use_virtual_clock(bool on);
  void advance_virtual_clock(uint64_t ns);
  uint64_t now_ns() const;
  // Every object created in this session so far, in creation order.
  std::vector<CreationRecord> creations() const;

  struct State;

 private:
  friend class Runtime;
  explicit Session(std::shared_ptr<State> state);
  std::shared_ptr<State> state_;
};

class Runtime {
 public:
  struct Options {
    // The built-in folder (next to the executable: ../lib/texplore/plugins)
    // and the folders in TEXPLORE_PLUGIN_PATH (colon-separated).
    bool use_default_paths = true;
    std::vector<std::string> extra_paths;   // scanned after the defaults
    std::vector<std::string> plugin_files;  // loaded explicitly; errors throw
    LogSink log;                            // default: warnings+ to stderr
    LogLevel log_level = LogLevel::warning;
  };

  Runtime();
  explicit Runtime(Options options);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // Scans a folder for plugin libraries (*.so). Files that are not texplore
  // plugins are skipped and recorded in problems().
  void add_search_path(const std::string& dir);
  // Loads one library; any problem (missing file, dlopen failure, no entry
  // symbol, ABI mismatch, a malformed or short vtable, a NULL required
  // function, duplicate name) throws tx::Error naming the file. Factories of
  // kinds this host does not know are skipped with a warning. [any]
  void load_file(const std::string& file);

  std::vector<PluginInfo> plugins() const;
  const PluginInfo* find(const std::string& name) const;
  // "file: reason" for every library skipped during scans.
  std::vector<std::string> problems() const;
  std::vector<std::string> search_paths() const;
  // The packages found on the search folders, by name.
  std::vector<PackageInfo> packages() const;

  // Creates an object of `kind` named `name`. Throws tx::Error with a
  // one-line message: unknown plugin (with the known names of that kind),
  // wrong kind, parameters refused by the schema or by the plugin.
  tx::Object create(tx_kind kind, const std::string& name, const CreateRequest& request);

  // The host services handed to plugins (of the default session).
  const tx_host* host() const;

  // A new session: objects sharing one clock, e.g. one trial's.
  std::unique_ptr<Session> new_session();
  // The session create(), host() and the clock functions below act on.
  Session& default_session();
  const Session& default_session() const;

  // Deterministic mode of the default session.
  void use_virtual_clock(bool on);
  void advance_virtual_clock(uint64_t ns);
  uint64_t now_ns() const;

  // The built-in plugin folder for this executable.
  static std::string builtin_plugin_dir();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace texplore
