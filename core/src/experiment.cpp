#include "texplore/core/experiment.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "call_board.hpp"
#include "folder_lock.hpp"
#include "scheduler.hpp"
#include "texplore/core/mpi.hpp"
#include "texplore/core/progress.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk/error.hpp"

namespace fs = std::filesystem;

namespace texplore {

namespace detail {

namespace {
// The trial the calling thread runs, for the warnings of a shared Runtime.
thread_local uint32_t current_trial = 0;
}  // namespace

struct RunRuntimes::Impl {
  std::vector<std::string> plugin_paths;
  std::function<void(const std::string&)> warn;
  std::mutex mutex;
  std::map<uint32_t, std::unique_ptr<Runtime>> loaded;
};

RunRuntimes::RunRuntimes(std::vector<std::string> plugin_paths, std::function<void(const std::string&)> warn)
    : impl_(std::make_unique<Impl>()) {
  impl_->plugin_paths = std::move(plugin_paths);
  impl_->warn = std::move(warn);
}
RunRuntimes::~RunRuntimes() = default;

Runtime& RunRuntimes::get(uint32_t run, const Config& config) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = impl_->loaded.find(run);
  if (it != impl_->loaded.end()) return *it->second;
  Runtime::Options ro;
  ro.extra_paths = impl_->plugin_paths;
  if (impl_->warn) {
    ro.log = [warn = impl_->warn](LogLevel level, const std::string& source, const std::string& message) {
      static const char* names[] = {"debug", "info", "warning", "error"};
      warn("texplore: " + std::string(names[static_cast<int>(level)]) + ": trial " +
           std::to_string(current_trial + 1) + ": " + source + ": " + message);
    };
  }
  auto rt = std::make_unique<Runtime>(ro);
  load_config_plugins(*rt, config);
  return *impl_->loaded.emplace(run, std::move(rt)).first->second;
}

TrialRecord execute_trial(RunRuntimes& runtimes, uint32_t run, const Config& config, uint32_t trial,
                          const std::atomic<bool>* stop, const EpisodeCallback& on_episode,
                          const std::string& worker, CallBoard* board) {
  TrialResult r;
  current_trial = trial;
  try {
    Runtime* runtime = nullptr;
    {
      const CallScope w(board, kActSlot, PluginCall::load_plugins);
      runtime = &runtimes.get(run, config);
    }
    r = run_trial(*runtime, config, trial, on_episode, stop, board);
  } catch (const std::exception& e) {
    r.trial = trial;
    r.seed = trial_seed(config, trial);
    r.failed = true;
    r.error = e.what();
  }
  return trial_record(r, worker);
}

TrialEnvironment trial_environment(RunRuntimes& runtimes, const ExperimentOptions& o, const std::atomic<bool>* stop,
                                   std::function<void(const std::string&)> warn, const std::string& worker) {
  TrialEnvironment env;
  env.runtimes = &runtimes;
  env.program = o.trial_program;
  env.plugin_paths = o.plugin_paths;
  env.warn = std::move(warn);
  env.stop = stop;
  env.stop_now = o.stop_now;
  env.worker = worker;
  return env;
}

TrialRecord run_trial_job(const TrialEnvironment& env, const TrialJob& job, const EpisodeCallback& on_episode,
                          CallBoard* board) {
  if (job.isolated) return run_trial_in_child(env, job, on_episode);
  if (board) reset_board(*board, job.config->experiment.call_timeout);
  return execute_trial(*env.runtimes, job.run, *job.config, job.trial, env.stop, on_episode, env.worker, board);
}

std::string trial_ranges(const std::vector<uint32_t>& trials) {
  std::string out;
  for (size_t i = 0; i < trials.size();) {
    size_t j = i;
    while (j + 1 < trials.size() && trials[j + 1] == trials[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") + std::to_string(trials[i] + 1);
    if (j > i) out += "-" + std::to_string(trials[j] + 1);
    i = j + 1;
  }
  return out;
}

bool interrupted(const Config& config, const TrialResult& r, const std::atomic<bool>* stop) {
  if (r.failed) return false;
  // The runners mark a trial whose episode the stop flag cut short; a trial
  // that has fewer episodes than configured cannot be complete either.
  return r.interrupted || (stop && stop->load() && r.episodes.size() < config.experiment.episodes);
}

}  // namespace detail

namespace {

std::string hostname() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "localhost";
  return buf;
}

std::string worker_name() {
  if (mpi::active())
    return "rank " + std::to_string(mpi::rank()) + " of " + std::to_string(mpi::size()) + " on " + hostname();
  return "local on " + hostname();
}

unsigned default_jobs(unsigned requested) {
  if (requested) return requested;
  unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (mpi::active()) cores = std::max(1u, cores / static_cast<unsigned>(std::max(1, mpi::local_size())));
  return cores;
}

struct RunState {
  std::string name;
  std::string rel;  // folder relative to the output folder ("." for a single run)
  std::string dir;  // output/rel
  std::string resolved;
  std::string origin;  // the name `config` was parsed under (its locations)
  Config config;  // parsed back from `resolved`: what every rank runs
  // Some object of the run comes from a library outside the built-in
  // plugin folder (automatic isolation), and whether its trials run isolated.
  bool outside_plugins = false;
  bool isolated = false;
  std::vector<std::pair<std::string, std::string>> settings;
  std::string spec_json = "null";
  std::vector<std::string> feature_names, action_names;  // of the env (for actions.csv)
  std::map<uint32_t, TrialRecord> saved;
  // A run of the folder that a partial run (--run) keeps as it is: none of
  // its trials runs, not even a failed one ('texplore run --resume' does).
  bool kept = false;
  size_t failed() const {
    size_t n = 0;
    for (const auto& kv : saved) n += kv.second.result.failed ? 1 : 0;
    return n;
  }
  bool done(uint32_t trial) const {
    auto it = saved.find(trial);
    return it != saved.end() && !it->second.result.failed;
  }
};

std::string spec_json(const tx::EnvSpec& s) {
  std::ostringstream os;
  os << "{\"env\": " << json_string(s.name) << ", \"features\": [";
  for (size_t i = 0; i < s.features.size(); ++i) {
    const auto& f = s.features[i];
    os << (i ? ", " : "") << "{\"name\": " << json_string(f.name) << ", \"min\": " << json_number(f.min)
       << ", \"max\": " << json_number(f.max) << ", \"integer\": " << (f.is_integer ? "true" : "false") << "}";
  }
  os << "], \"actions\": [";
  for (size_t i = 0; i < s.actions.size(); ++i) os << (i ? ", " : "") << json_string(s.actions[i]);
  os << "]}";
  return os.str();
}

Runtime::Options runtime_options(const ExperimentOptions& o) {
  Runtime::Options ro;
  ro.extra_paths = o.plugin_paths;
  return ro;
}

// Composes `run` once on `rt`, so every parameter is checked by its plugin;
// in a sweep, an error names the run.
tx::EnvSpec compose_once(Runtime& rt, const SweepPlan& plan, const SweepRun& run) {
  load_config_plugins(rt, run.config);
  try {
    return compose(rt, run.config, trial_seed(run.config, 0)).spec;
  } catch (const tx::Error& e) {
    if (!plan.is_sweep) throw;
    throw tx::Error(e.status(), std::string(e.what()) + " (in sweep run '" + run.name + "')");
  }
}

// Whether an object `rt` created comes from a library outside the built-in
// plugin folder: code that texplore's tests do not vouch for.
bool uses_outside_plugins(const Runtime& rt) {
  std::error_code ec;
  const fs::path builtin = fs::weakly_canonical(Runtime::builtin_plugin_dir(), ec);
  for (const auto& r : rt.default_session().creations())
    if (fs::weakly_canonical(r.file, ec).parent_path() != builtin) return true;
  return false;
}

// Where the trials of a run execute (see Isolation). Throws when isolation
// is asked for but this program cannot start trial processes.
bool isolated_run(const Config& config, bool outside_plugins, const ExperimentOptions& o) {
  const Isolation choice = o.isolation != Isolation::automatic ? o.isolation : config.experiment.isolate;
  if (choice == Isolation::automatic) return outside_plugins && !o.trial_program.empty();
  if (choice == Isolation::isolated && o.trial_program.empty())
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, config.file + ": experiment.isolate: this program cannot run trials "
                                                           "in processes of their own (the texplore command can)");
  return choice == Isolation::isolated;
}

std::string yaml_node_json(const YAML::Node& n);

const char* kIndexFormat = "texplore-experiment/1";

std::string without_trailing_slashes(std::string dir) {
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}

// The entries of `dir` other than the lock file, up to `limit` of them.
std::vector<std::string> folder_entries(const std::string& dir, size_t limit) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end && names.size() < limit; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n != detail::FolderLock::kFileName) names.push_back(n);
  }
  return names;
}

// Why `index` is not the index of a texplore experiment ("" when it is).
// Read before anything is written into its folder.
std::string index_problem(const std::string& index) {
  YAML::Node j;
  try {
    j = YAML::LoadFile(index);
  } catch (const YAML::Exception& e) {
    return "damaged: " + e.msg;
  }
  const YAML::Node& c = j;
  if (!c.IsMap() || !c["format"] || !c["format"].IsScalar())
    return std::string("not a texplore index (it has no \"format\": \"") + kIndexFormat + "\")";
  if (c["format"].Scalar() != kIndexFormat)
    return "not a texplore index this version reads (its format is '" + c["format"].Scalar() + "', expected '" +
           kIndexFormat + "')";
  return "";
}

// A run folder named in an index is the folder itself or one subfolder:
// a damaged index must not send writes elsewhere.
bool valid_run_dir(const std::string& rel) {
  return rel == "." || (!rel.empty() && rel != ".." && rel.find('/') == std::string::npos);
}

// The `plugins.paths` folders that do not exist: the loader skips them
// without a word, so a typo would only show as an unknown plugin.
void warn_missing_plugin_folders(const std::vector<const Config*>& configs,
                                 const std::function<void(const std::string&)>& warn) {
  std::vector<std::string> seen;
  for (const Config* c : configs) {
    const ParamNode* list = nullptr;
    if (c->root && c->root->get("plugins")) list = c->root->get("plugins")->get("paths");
    for (size_t i = 0; i < c->plugin_paths.size(); ++i) {
      const std::string& dir = c->plugin_paths[i];
      std::error_code ec;
      if (fs::is_directory(dir, ec) || std::find(seen.begin(), seen.end(), dir) != seen.end()) continue;
      seen.push_back(dir);
      std::string where = c->file;
      if (list && list->type == TX_NODE_LIST && i < list->items.size()) where = list->items[i]->location;
      else if (list) where = list->location;
      warn("texplore: warning: " + where + ": plugins.paths: '" + dir +
           "' is not a folder; no plugins are loaded from it");
    }
  }
}

std::vector<const Config*> configs_of(const SweepPlan& plan) {
  std::vector<const Config*> configs;
  for (const auto& r : plan.runs) configs.push_back(&r.config);
  return configs;
}

// Lines on the options' error stream (warnings before the progress display).
std::function<void(const std::string&)> error_lines(const ExperimentOptions& o) {
  return [&o](const std::string& s) { *o.err << s << "\n"; };
}

class Store {
 public:
  std::string root;
  std::string name, file;
  bool is_sweep = false;
  std::vector<RunState> runs;

  std::shared_ptr<detail::FolderLock> lock;

  void prepare(const SweepPlan& plan, const ExperimentOptions& o) {
    root = without_trailing_slashes(plan.output);
    if (root.empty())
      throw tx::Error(TX_ERR_INVALID_ARGUMENT, (plan.file.empty() ? std::string("experiment") : plan.file) +
                                                   ": the output folder is empty; set experiment.output or "
                                                   "--output to a folder");
    name = plan.name;
    file = plan.file;
    is_sweep = plan.is_sweep;
    for (const auto& run : plan.runs) {
      RunState st;
      st.name = run.name;
      st.rel = plan.is_sweep ? run.name : ".";
      st.dir = plan.is_sweep ? root + "/" + run.name : root;
      st.settings = run.assignments;
      // Every run is checked before anything is written or run.
      Runtime rt(runtime_options(o));
      const tx::EnvSpec spec = compose_once(rt, plan, run);
      st.spec_json = spec_json(spec);
      for (const auto& f : spec.features) st.feature_names.push_back(f.name);
      st.action_names = spec.actions;
      Config out = run.config;
      out.experiment.output = st.dir;
      st.resolved = "# texplore: the resolved configuration of run '" + run.name + "'" +
                    (plan.is_sweep ? " of the sweep in " + plan.file : " from " + plan.file) + "\n";
      for (const auto& s : run.assignments) st.resolved += "# sweep: " + s.first + " = " + s.second + "\n";
      st.resolved += resolved_config_yaml(out, &rt);
      st.origin = st.dir + "/config.resolved.yaml";
      st.config = parse_config(st.resolved, st.origin);
      st.outside_plugins = uses_outside_plugins(rt);
      st.isolated = isolated_run(st.config, st.outside_plugins, o);
      runs.push_back(std::move(st));
    }
    std::vector<RunState> old_runs = claim_fresh(o, plan.partial);
    std::error_code ec;
    for (const auto& st : runs) fs::remove_all(st.dir + "/trials", ec);
    for (const auto& st : runs) {
      write_file_atomic(st.dir + "/config.resolved.yaml", st.resolved);
      fs::create_directories(st.dir + "/trials", ec);
      if (ec) throw tx::Error(TX_ERR_STATE, st.dir + "/trials: cannot create folder: " + ec.message());
    }
    if (!old_runs.empty()) keep_other_runs(std::move(old_runs), plan.file_runs);
    write_index();
  }

  // A partial run into its experiment's folder: the new runs and the
  // folder's others (`old_runs`, kept as they are), in the file's order
  // (`file_runs`); runs the file no longer has follow, in the folder's order.
  void keep_other_runs(std::vector<RunState> old_runs, const std::vector<std::string>& file_runs) {
    for (auto& old : old_runs) old.kept = true;
    std::vector<RunState> all = std::move(runs);
    for (auto& old : old_runs) all.push_back(std::move(old));
    auto position = [&](const std::string& run) {
      return static_cast<size_t>(std::find(file_runs.begin(), file_runs.end(), run) - file_runs.begin());
    };
    std::stable_sort(all.begin(), all.end(),
                     [&](const RunState& a, const RunState& b) { return position(a.name) < position(b.name); });
    runs = std::move(all);
  }

  size_t kept_saved() const {
    size_t n = 0;
    for (const auto& r : runs) n += r.kept ? r.saved.size() : 0;
    return n;
  }

  // Takes the folder of a fresh run: creates it, or accepts an empty one or
  // one holding a finished experiment (which is replaced). Anything else is
  // refused before it is changed: a folder that is not texplore's (not even
  // a lock file is put into it), a damaged experiment, an unfinished one,
  // and one another process owns.
  // With `partial` (--run), a folder holding a finished experiment of the
  // same name keeps its other runs: they are returned, with their trials,
  // for the index.
  std::vector<RunState> claim_fresh(const ExperimentOptions& o, bool partial) {
    const std::string index = root + "/index.json", lock_file = root + "/" + detail::FolderLock::kFileName;
    std::error_code ec;
    const bool exists = fs::exists(root, ec);
    if (exists && !fs::is_directory(root, ec)) throw tx::Error(TX_ERR_STATE, root + ": is not a folder");
    if (!exists) {
      fs::create_directories(root, ec);
      if (ec) throw tx::Error(TX_ERR_STATE, root + ": cannot create folder: " + ec.message());
    } else if (!fs::exists(lock_file, ec)) {
      if (!fs::exists(index, ec)) refuse_if_foreign();
      else if (const std::string problem = index_problem(index); !problem.empty()) refuse_index(index, problem);
    }
    lock = detail::FolderLock::acquire(root, error_lines(o));
    // Under the lock, what the folder holds is settled.
    if (!fs::exists(index, ec)) {
      refuse_if_foreign();
      return {};
    }
    if (const std::string problem = index_problem(index); !problem.empty()) refuse_index(index, problem);
    Store old;
    try {
      old.load(root, nullptr);
    } catch (const std::exception& e) {
      throw tx::Error(TX_ERR_STATE, root + ": holds a damaged experiment, which is not replaced: " + e.what() +
                                        " (nothing was changed; remove the folder to start again, or choose "
                                        "another output folder)");
    }
    if (old.saved() < old.trials())
      throw tx::Error(TX_ERR_STATE, root + ": holds an unfinished experiment (" + std::to_string(old.saved()) +
                                        " of " + std::to_string(old.trials()) +
                                        " trials saved); continue it with 'texplore run --resume " + root +
                                        "', or remove the folder to start again");
    if (partial && old.is_sweep && old.name == name) {
      std::vector<RunState> others;
      std::string replaced;
      size_t removed = 0;
      for (auto& r : old.runs) {
        bool chosen = false;
        for (const auto& st : runs) chosen = chosen || st.name == r.name;
        if (!chosen) {
          others.push_back(std::move(r));
          continue;
        }
        replaced += (replaced.empty() ? "" : ", ") + r.name;
        removed += r.saved.size();
      }
      error_lines(o)("texplore: keeping the other " + std::to_string(others.size()) + " of the " +
                     std::to_string(old.runs.size()) + " runs in " + root +
                     (replaced.empty() ? std::string()
                                       : "; replacing " + replaced + " (" + std::to_string(removed) +
                                             " saved trials are removed)"));
      return others;
    }
    // Replacing a finished experiment is allowed, but never silently.
    error_lines(o)("texplore: replacing the finished experiment in " + root + " (" + std::to_string(old.saved()) +
                   " saved trials of " + std::to_string(old.runs.size()) + (old.runs.size() == 1 ? " run" : " runs") +
                   " are removed; give --output another folder to keep them)");
    return {};
  }

  void refuse_if_foreign() const {
    const std::vector<std::string> entries = folder_entries(root, 4);
    if (entries.empty()) return;
    std::string list;
    for (size_t i = 0; i < entries.size() && i < 3; ++i) list += (i ? ", '" : "'") + entries[i] + "'";
    if (entries.size() > 3) list += ", ...";
    throw tx::Error(TX_ERR_STATE, root + ": not a texplore results folder (no index.json; it holds " + list +
                                      "); nothing was changed: choose another output folder, or empty this one");
  }

  [[noreturn]] void refuse_index(const std::string& index, const std::string& problem) const {
    throw tx::Error(TX_ERR_STATE, index + ": " + problem + "; nothing was changed: choose another output folder, "
                                                        "or remove this one to start again");
  }

  // Takes the folder of an experiment to continue: it must hold a texplore
  // index, checked before a lock file is put into it. A folder with a lock
  // file is locked first, so that one another process is still preparing
  // (no index.json yet) is reported as in use.
  void claim_for_resume(const std::string& dir, const std::function<void(const std::string&)>& warn) {
    root = without_trailing_slashes(dir);
    if (root.empty()) throw tx::Error(TX_ERR_INVALID_ARGUMENT, "--resume expects an experiment folder, got ''");
    std::error_code ec;
    if (!fs::exists(root + "/" + detail::FolderLock::kFileName, ec)) require_resumable_index();
    lock = detail::FolderLock::acquire(root, warn);
    require_resumable_index();
    load(root, warn);
  }

  void require_resumable_index() const {
    const std::string index = root + "/index.json";
    std::error_code ec;
    if (!fs::exists(index, ec))
      throw tx::Error(TX_ERR_NOT_FOUND, root + ": no index.json here: not an experiment folder written by "
                                              "'texplore run' or 'texplore sweep'");
    if (const std::string problem = index_problem(index); !problem.empty())
      throw tx::Error(TX_ERR_STATE, index + ": " + problem + "; nothing was changed");
  }

  void load(const std::string& dir, const std::function<void(const std::string&)>& warn) {
    root = without_trailing_slashes(dir);
    const std::string index = root + "/index.json";
    std::error_code ec;
    if (!fs::exists(index, ec))
      throw tx::Error(TX_ERR_NOT_FOUND, root + ": no index.json here: not an experiment folder written by "
                                              "'texplore run' or 'texplore sweep'");
    if (const std::string problem = index_problem(index); !problem.empty())
      throw tx::Error(TX_ERR_STATE, index + ": " + problem);
    YAML::Node j;
    try {
      j = YAML::LoadFile(index);
    } catch (const YAML::Exception& e) {
      throw tx::Error(TX_ERR_STATE, index + ": unreadable: " + e.msg);
    }
    try {
      const YAML::Node& c = j;
      name = c["name"].as<std::string>("");
      file = c["file"].as<std::string>("");
      is_sweep = c["sweep"].as<bool>(false);
      if (!c["runs"] || !c["runs"].IsSequence() || c["runs"].size() == 0)
        throw tx::Error(TX_ERR_STATE, index + ": damaged: it lists no runs");
      for (const auto& r : c["runs"]) {
        RunState st;
        st.name = r["name"].as<std::string>();
        st.rel = r["dir"].as<std::string>();
        if (!valid_run_dir(st.rel))
          throw tx::Error(TX_ERR_STATE, index + ": damaged: run '" + st.name + "' has the folder '" + st.rel +
                                            "', which is not inside the experiment folder");
        st.dir = st.rel == "." ? root : root + "/" + st.rel;
        for (const auto& s : r["settings"])
          st.settings.emplace_back(s["path"].as<std::string>(), s["value"].as<std::string>());
        if (r["spec"]) {
          st.spec_json = yaml_node_json(r["spec"]);
          for (const auto& f : r["spec"]["features"]) st.feature_names.push_back(f["name"].as<std::string>(""));
          for (const auto& name : r["spec"]["actions"]) st.action_names.push_back(name.as<std::string>(""));
        }
        const std::string cfg_file = st.dir + "/config.resolved.yaml";
        st.resolved = read_text_file(cfg_file, "resolved configuration");
        st.origin = cfg_file;
        st.config = parse_config(st.resolved, cfg_file);
        st.config.experiment.output = st.dir;
        runs.push_back(std::move(st));
      }
    } catch (const YAML::Exception& e) {
      throw tx::Error(TX_ERR_STATE, index + ": not a texplore index: " + e.msg);
    }
    for (auto& st : runs) {
      for (uint32_t t = 0; t < st.config.experiment.trials; ++t) {
        const std::string f = st.dir + "/trials/" + trial_file_name(t);
        if (!fs::exists(f, ec)) continue;
        try {
          TrialRecord rec = parse_trial_file(read_text_file(f, "trial file"), f);
          if (rec.result.trial != t) throw tx::Error(TX_ERR_STATE, f + ": holds trial " + std::to_string(rec.result.trial));
          st.saved[t] = std::move(rec);
        } catch (const std::exception& e) {
          if (warn) warn(std::string("texplore: warning: ") + e.what() + " (the trial will run again)");
        }
      }
    }
  }

  size_t trials() const {
    size_t n = 0;
    for (const auto& r : runs) n += r.config.experiment.trials;
    return n;
  }
  size_t saved() const {
    size_t n = 0;
    for (const auto& r : runs) n += r.saved.size();
    return n;
  }
  size_t failed() const {
    size_t n = 0;
    for (const auto& r : runs) n += r.failed();
    return n;
  }

  // Saves a finished trial and everything derived from it.
  void save(uint32_t run, const std::string& text) {
    RunState& st = runs.at(run);
    TrialRecord rec = parse_trial_file(text, "trial result");
    write_file_atomic(st.dir + "/trials/" + trial_file_name(rec.result.trial), text);
    st.saved[rec.result.trial] = std::move(rec);
    write_aggregates(st);
    write_index();
  }

  void write_aggregates(const RunState& st) {
    std::string csv = episodes_csv_header();
    std::vector<TrialResult> trials;
    for (const auto& kv : st.saved) {
      for (const auto& e : kv.second.result.episodes) csv += episode_csv_row(e);
      trials.push_back(kv.second.result);
    }
    write_file_atomic(st.dir + "/episodes.csv", csv);
    write_file_atomic(st.dir + "/summary.json", summary_json(st.config, trials));
    if (st.config.experiment.accuracy_every) {
      // experiment.model_accuracy: one row per measurement (docs/experiments.md).
      write_file_atomic(st.dir + "/model_accuracy.csv", model_accuracy_csv(trials));
    }
    if (!st.config.experiment.record_actions.empty())
      write_file_atomic(st.dir + "/actions.csv", action_uses_csv(trials, st.feature_names, st.action_names));
    const bool learns_weights = std::any_of(trials.begin(), trials.end(),
                                            [](const TrialResult& t) { return !t.strategy_names.empty(); });
    if (learns_weights) write_file_atomic(st.dir + "/strategies.csv", strategies_csv(trials));
  }

  void write_index() {
    std::ostringstream os;
    os << "{\n  \"format\": \"texplore-experiment/1\",\n  \"name\": " << json_string(name)
       << ",\n  \"file\": " << json_string(file) << ",\n  \"sweep\": " << (is_sweep ? "true" : "false")
       << ",\n  \"trials\": " << trials() << ",\n  \"saved\": " << saved() << ",\n  \"failed\": " << failed()
       << ",\n  \"runs\": [\n";
    for (size_t i = 0; i < runs.size(); ++i) {
      const RunState& r = runs[i];
      os << "    {\"name\": " << json_string(r.name) << ", \"dir\": " << json_string(r.rel)
         << ", \"trials\": " << r.config.experiment.trials << ", \"episodes\": " << r.config.experiment.episodes
         << ", \"saved\": " << r.saved.size() << ", \"failed\": " << r.failed() << ",\n     \"settings\": [";
      for (size_t k = 0; k < r.settings.size(); ++k)
        os << (k ? ", " : "") << "{\"path\": " << json_string(r.settings[k].first)
           << ", \"value\": " << json_string(r.settings[k].second) << "}";
      os << "],\n     \"summary\": " << json_string(r.rel == "." ? "summary.json" : r.rel + "/summary.json")
         << ", \"episodes_csv\": " << json_string(r.rel == "." ? "episodes.csv" : r.rel + "/episodes.csv")
         << ",\n     \"spec\": " << r.spec_json << "}" << (i + 1 < runs.size() ? ",\n" : "\n");
    }
    os << "  ]\n}\n";
    write_file_atomic(root + "/index.json", os.str());
  }
};

std::string yaml_node_json(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      std::string s = "{";
      bool first = true;
      for (const auto& kv : n) {
        s += (first ? "" : ", ") + json_string(kv.first.Scalar()) + ": " + yaml_node_json(kv.second);
        first = false;
      }
      return s + "}";
    }
    case YAML::NodeType::Sequence: {
      std::string s = "[";
      bool first = true;
      for (const auto& v : n) {
        s += (first ? "" : ", ") + yaml_node_json(v);
        first = false;
      }
      return s + "]";
    }
    case YAML::NodeType::Scalar: {
      const std::string& v = n.Scalar();
      if (n.Tag() == "!") return json_string(v);  // it was quoted
      if (v == "true" || v == "false" || v == "null") return v;
      char* end = nullptr;
      std::strtod(v.c_str(), &end);
      if (!v.empty() && end && *end == 0) return v;
      return json_string(v);
    }
    default: return "null";
  }
}

// The trials saved so far, for the lines that say what a stop kept:
// "trials 1-3, 5" for one run; per run ("a: 1-3; b: none") for a sweep.
// What each run learned, as the summaries have it: the mean return of the
// first and last 10 episodes with 95% CIs across trials, and the CPU time.
std::string learned_table(const Store& store) {
  std::vector<std::array<std::string, 5>> rows;
  rows.push_back({"run", "trials", "first 10 episodes", "last 10 episodes", "CPU s/trial"});
  auto pm = [](const MeanCI& m) {
    char buf[64];
    if (m.n == 0) return std::string("-");
    if (m.n < 2) std::snprintf(buf, sizeof(buf), "%.2f", m.mean);
    else std::snprintf(buf, sizeof(buf), "%.2f ± %.2f", m.mean, m.half_width);
    return std::string(buf);
  };
  for (const auto& run : store.runs) {
    std::vector<TrialResult> trials;
    for (const auto& kv : run.saved) trials.push_back(kv.second.result);
    const FirstLast fl = first_last_10(trials);
    const MeanCI cpu = cpu_time_per_trial(trials);
    char cpu_text[32];
    if (cpu.n == 0) std::snprintf(cpu_text, sizeof(cpu_text), "-");
    else std::snprintf(cpu_text, sizeof(cpu_text), "%.1f", cpu.mean);
    rows.push_back({run.name, std::to_string(fl.first10.n), pm(fl.first10), pm(fl.last10), cpu_text});
  }
  // Column widths in characters ("±" is one, two bytes).
  auto width = [](const std::string& t) {
    size_t w = 0;
    for (unsigned char c : t) w += (c & 0xC0) != 0x80;
    return w;
  };
  std::array<size_t, 5> w{};
  for (const auto& r : rows)
    for (size_t c = 0; c < 5; ++c) w[c] = std::max(w[c], width(r[c]));
  std::string out;
  for (const auto& r : rows) {
    std::string line;
    for (size_t c = 0; c < 5; ++c) {
      line += r[c];
      if (c + 1 < 5) line += std::string(w[c] - width(r[c]) + 2, ' ');
    }
    out += line + "\n";
  }
  return out;
}

std::string saved_trials_text(const Store& store) {
  auto saved_of = [](const RunState& r) {
    std::vector<uint32_t> t;
    for (const auto& kv : r.saved) t.push_back(kv.first);
    return t;
  };
  if (store.runs.size() == 1) {
    const auto t = saved_of(store.runs[0]);
    return t.empty() ? "none" : std::string(t.size() == 1 ? "trial " : "trials ") + detail::trial_ranges(t);
  }
  constexpr size_t kShown = 4;
  std::string text;
  for (size_t i = 0; i < store.runs.size() && i < kShown; ++i) {
    const auto t = saved_of(store.runs[i]);
    text += (i ? "; " : "") + store.runs[i].name + ": " + (t.empty() ? "none" : detail::trial_ranges(t));
  }
  if (store.runs.size() > kShown) text += "; ... (index.json lists every run)";
  return text;
}

// The failed trials, in one line: how many, which, and the first error.
std::string failed_trials_line(const Store& store, size_t total) {
  size_t failed = 0;
  std::string first, which;
  for (const auto& r : store.runs) {
    std::vector<uint32_t> t;
    for (const auto& kv : r.saved) {
      if (!kv.second.result.failed) continue;
      t.push_back(kv.first);
      if (first.empty()) first = kv.second.result.error;
    }
    if (t.empty()) continue;
    failed += t.size();
    which += (which.empty() ? "" : "; ") + (store.runs.size() > 1 ? r.name + ": " : "") +
             (t.size() == 1 ? "trial " : "trials ") + detail::trial_ranges(t);
  }
  return "texplore: " + std::to_string(failed) + " of " + std::to_string(total) + " trials failed (" + which +
         "; the first: " + first + "); they are saved as failed, and 'texplore run --resume " + store.root +
         "' runs only them again";
}

// How long a stop at once waits for trials to end before it leaves them:
// far more than a step takes, far less than anyone waits for Ctrl-C.
constexpr auto kStopAtOnceGrace = std::chrono::milliseconds(1000);
// How long the other trials get to end when the watchdog stops the run.
constexpr auto kWatchdogGrace = std::chrono::milliseconds(2000);

// Runs every task: `jobs` trial threads here, and other ranks under MPI.
ExperimentOutcome execute(Store& store, const ExperimentOptions& o, size_t already_saved) {
  std::atomic<bool> own_stop{false};
  std::atomic<bool>* stop = o.stop ? o.stop : &own_stop;
  const unsigned jobs = default_jobs(o.jobs);
  const bool distributed = mpi::active() && mpi::size() > 1;

  std::vector<detail::Task> tasks;
  for (uint32_t r = 0; r < store.runs.size(); ++r)
    for (uint32_t t = 0; t < store.runs[r].config.experiment.trials; ++t)
      if (!store.runs[r].kept && !store.runs[r].done(t)) tasks.push_back({r, t});

  Progress::Mode mode = o.live ? Progress::Mode::live : Progress::automatic(o.quiet);
  Progress progress(mode, *o.out, *o.err);
  progress.set_heartbeat(o.heartbeat_seconds);
  std::vector<Progress::RunInfo> infos;
  for (const auto& r : store.runs) {
    Progress::RunInfo info;
    info.name = r.name;
    info.episodes = r.config.experiment.episodes;
    info.already_done = 0;
    for (uint32_t t = 0; t < r.config.experiment.trials; ++t)
      (r.kept || r.done(t) ? info.already_done : info.trials) += 1;
    infos.push_back(info);
  }

  ExperimentOutcome out;
  if (o.keep_folder_lock) out.folder_lock = store.lock;
  out.output = store.root;
  out.runs = store.runs.size();
  out.trials = store.trials();

  bool realtime = false;
  size_t isolated_runs = 0;
  for (const auto& r : store.runs) {
    realtime = realtime || !r.config.architecture.deterministic;
    isolated_runs += r.isolated ? 1 : 0;
  }
  {
    std::ostringstream os;
    os << "texplore: " << tasks.size() << " trial" << (tasks.size() == 1 ? "" : "s") << " of " << store.runs.size()
       << " run" << (store.runs.size() == 1 ? "" : "s");
    if (already_saved) os << " (" << already_saved << " already saved)";
    const size_t used = std::max<size_t>(1, std::min<size_t>(jobs, tasks.size()));
    os << " on " << used << " thread" << (used == 1 ? "" : "s");
    if (distributed) os << " x " << mpi::size() << " MPI ranks";
    if (isolated_runs)
      os << (isolated_runs == store.runs.size() ? ", each trial in a process of its own" : ", some isolated");
    os << " -> " << store.root;
    progress.note(os.str());
    if (realtime && (jobs > 1 || distributed))
      progress.note("texplore: note: real-time (non-deterministic) runs share the cores with each other; use "
                    "--jobs 1 for timing-faithful results");
  }
  progress.begin(infos);

  // The queue every local thread and remote rank takes from.
  std::mutex qm;
  size_t next = 0;
  auto take = [&](detail::Task& t) {
    std::lock_guard<std::mutex> lock(qm);
    if (stop->load() || next >= tasks.size()) return false;
    t = tasks[next++];
    return true;
  };

  struct Finished {
    detail::Task task;
    std::string text;  // trial file text; empty when interrupted
    TrialResult result;
  };
  std::mutex fm;
  std::condition_variable fcv;
  std::deque<Finished> finished;
  std::atomic<unsigned> threads_alive{0};
  const std::string worker = worker_name();
  auto warn = [&progress](const std::string& s) { progress.warn(s); };
  detail::RunRuntimes runtimes(o.plugin_paths, warn);
  const detail::TrialEnvironment env = detail::trial_environment(runtimes, o, stop, warn, worker);

  // A trial thread as the watchdog sees it: the board of its in-process
  // trial (an isolated trial's thread watches its process itself) and the
  // episodes that trial finished, for its record should it get stuck.
  struct Slot {
    detail::CallBoard board{};
    std::mutex m;
    bool watched = false;  // an in-process trial is running
    bool exited = false;   // the thread is done
    detail::Task task;
    std::vector<EpisodeRecord> episodes;
  };
  const unsigned nthreads = static_cast<unsigned>(std::min<size_t>(jobs, tasks.size()));
  std::vector<std::unique_ptr<Slot>> slots;
  for (unsigned i = 0; i < nthreads; ++i) slots.push_back(std::make_unique<Slot>());

  std::vector<std::thread> threads;
  threads_alive = nthreads;
  for (unsigned i = 0; i < nthreads; ++i) {
    threads.emplace_back([&, i] {
      Slot& slot = *slots[i];
      detail::Task t;
      while (take(t)) {
        progress.trial_started(t.run, t.trial);
        const RunState& st = store.runs[t.run];
        detail::TrialJob job;
        job.run = t.run;
        job.trial = t.trial;
        job.config = &st.config;
        job.resolved = &st.resolved;
        job.origin = &st.origin;
        job.isolated = st.isolated;
        {
          std::lock_guard<std::mutex> lock(slot.m);
          slot.task = t;
          slot.episodes.clear();
          slot.watched = !job.isolated;
        }
        auto on_episode = [&progress, &slot, &t, &job](const EpisodeRecord& r) {
          progress.episode(t.run, r);
          if (job.isolated) return;
          std::lock_guard<std::mutex> lock(slot.m);
          slot.episodes.push_back(r);
        };
        TrialRecord rec = detail::run_trial_job(env, job, on_episode, &slot.board);
        {
          std::lock_guard<std::mutex> lock(slot.m);
          slot.watched = false;
        }
        Finished f;
        f.task = t;
        f.result = rec.result;
        if (!detail::interrupted(st.config, rec.result, stop)) f.text = trial_file_text(rec);
        std::lock_guard<std::mutex> lock(fm);
        finished.push_back(std::move(f));
        fcv.notify_all();
      }
      {
        std::lock_guard<std::mutex> lock(slot.m);
        slot.exited = true;
      }
      std::lock_guard<std::mutex> lock(fm);
      --threads_alive;
      fcv.notify_all();
    });
  }

  std::string fatal;
  tx_status fatal_status = TX_ERR_STATE;
  // Trials the watchdog recorded as failed while their thread was stuck: what
  // that thread may still bring back is not saved.
  std::vector<std::pair<uint32_t, uint32_t>> abandoned;
  auto save = [&](const detail::Task& t, const std::string& text, const TrialResult& result) {
    if (std::find(abandoned.begin(), abandoned.end(), std::make_pair(t.run, t.trial)) != abandoned.end()) return;
    if (text.empty()) {
      progress.trial_finished(t.run, result, true);
      return;
    }
    progress.trial_finished(t.run, result, false);
    if (!fatal.empty()) return;
    try {
      store.save(t.run, text);
      ++out.ran;
    } catch (const tx::Error& e) {
      fatal = e.what();
      fatal_status = e.status();
      stop->store(true);
    } catch (const std::exception& e) {
      fatal = e.what();
      stop->store(true);
    }
  };

  detail::RemoteHooks hooks;
  if (distributed) {
    std::vector<std::string> names, resolved;
    std::vector<bool> isolated;
    for (const auto& r : store.runs) {
      names.push_back(r.name);
      resolved.push_back(r.resolved);
      isolated.push_back(r.isolated);
    }
    detail::mpi_send_plan(names, resolved, isolated);
    hooks.take = take;
    hooks.result = [&](const detail::Task& t, const std::string& text) {
      TrialResult r;
      try {
        r = parse_trial_file(text, "trial from another rank").result;
      } catch (const std::exception& e) {
        progress.warn(std::string("texplore: warning: bad trial from another rank: ") + e.what());
        return;
      }
      save(t, text, r);
    };
    hooks.lost = [&](const detail::Task& t, bool) {
      TrialResult r;
      r.trial = t.trial;
      progress.trial_finished(t.run, r, true);
    };
    hooks.started = [&](const detail::Task& t) { progress.trial_started(t.run, t.trial); };
    hooks.episode = [&](uint32_t run, const EpisodeRecord& e) { progress.episode(run, e); };
  }

  // Leaves trial threads that did not end in time (stuck in a plugin call,
  // which nothing can interrupt in this process): says what is saved and
  // ends the process, since the threads can neither be joined nor outlive
  // the plugins they run in.
  auto leave_at_once = [&](int code, const std::string& why) {
    // Threads that are done are joined, the others let go: nothing is left
    // that a thread checker would report as leaked.
    for (size_t i = 0; i < threads.size(); ++i) {
      bool exited = false;
      {
        std::lock_guard<std::mutex> lock(slots[i]->m);
        exited = slots[i]->exited;
      }
      if (exited) threads[i].join();
      else threads[i].detach();
    }
    progress.end();
    *o.err << "texplore: " << why << ": " << store.saved() << " of " << store.trials() << " trials saved in "
           << store.root << " (" << saved_trials_text(store) << "); continue with: texplore run --resume "
           << store.root << "\n";
    o.out->flush();
    o.err->flush();
    std::fflush(nullptr);
    ::_exit(code);
  };

  bool watchdog_fired = false;
  std::string watchdog_line;
  size_t stuck_slot = 0;
  std::chrono::steady_clock::time_point watchdog_deadline, hard_deadline;
  bool hard = false;
  // The watchdog of in-process trials: a call past experiment.call_timeout
  // fails its trial, and stops the run (isolated trials are watched by their
  // own thread, which kills the trial's process instead).
  auto watch_in_process = [&] {
    if (watchdog_fired) return;
    const uint64_t now = detail::steady_now_ns();
    for (size_t i = 0; i < slots.size(); ++i) {
      Slot& slot = *slots[i];
      TrialRecord rec;
      detail::Task t;
      {
        std::lock_guard<std::mutex> lock(slot.m);
        if (!slot.watched) continue;
        const detail::ActiveCall late = detail::overdue_call(slot.board, now);
        if (late.call == detail::PluginCall::none) continue;
        t = slot.task;
        const Config& cfg = store.runs[t.run].config;
        TrialResult r;
        r.trial = t.trial;
        r.seed = trial_seed(cfg, t.trial);
        r.failed = true;
        r.error = detail::overdue_message(cfg, slot.board, late) +
                  "; a call cannot be stopped inside the texplore process, so the run stops (with --isolate "
                  "each trial runs in a process of its own, and only this one fails)";
        r.episodes = slot.episodes;
        rec = trial_record(r, worker);
      }
      watchdog_fired = true;
      stuck_slot = i;
      save(t, trial_file_text(rec), rec.result);
      abandoned.emplace_back(t.run, t.trial);
      watchdog_line = std::string("stopped: ") + (store.runs.size() > 1 ? "[" + store.runs[t.run].name + "] " : "") +
                      "trial " + std::to_string(t.trial + 1) + " is stuck in a plugin call (see above)";
      stop->store(true);
      watchdog_deadline = std::chrono::steady_clock::now() + kWatchdogGrace;
      return;
    }
  };

  bool remote_done = !distributed;
  // Often enough for the heartbeat to come on time.
  const auto wake = std::chrono::milliseconds(
      distributed ? 5 : std::clamp<long>(std::lround(o.heartbeat_seconds * 1000 / 2), 10, 200));
  while (true) {
    std::deque<Finished> batch;
    {
      std::unique_lock<std::mutex> lock(fm);
      fcv.wait_for(lock, wake,
                   [&] { return !finished.empty() || threads_alive == 0; });
      batch.swap(finished);
    }
    for (auto& f : batch) save(f.task, f.text, f.result);
    progress.heartbeat();
    watch_in_process();
    if (distributed && !remote_done) remote_done = detail::mpi_poll(hooks, stop->load());
    const auto now = std::chrono::steady_clock::now();
    if (!hard && o.stop_now && o.stop_now->load()) {
      hard = true;
      stop->store(true);
      hard_deadline = now + kStopAtOnceGrace;
    }
    std::unique_lock<std::mutex> lock(fm);
    if (threads_alive == 0 && finished.empty() && remote_done) break;
    if (!finished.empty()) continue;
    lock.unlock();
    if (hard && now >= hard_deadline) leave_at_once(130, "stopped at once");
    if (watchdog_fired) {
      // The other trials end after their step; the stuck one may never.
      bool others_done = true, stuck_done = false;
      for (size_t i = 0; i < slots.size(); ++i) {
        std::lock_guard<std::mutex> slot_lock(slots[i]->m);
        if (i == stuck_slot) stuck_done = slots[i]->exited;
        else others_done = others_done && slots[i]->exited;
      }
      const bool all_done = others_done && stuck_done;
      if (!all_done && ((others_done && remote_done) || now >= watchdog_deadline)) {
        std::deque<Finished> rest;
        {
          std::lock_guard<std::mutex> flock(fm);
          rest.swap(finished);
        }
        for (auto& f : rest) save(f.task, f.text, f.result);
        leave_at_once(3, watchdog_line);
      }
    }
  }
  for (auto& th : threads) th.join();
  {
    std::deque<Finished> rest;
    rest.swap(finished);
    for (auto& f : rest) save(f.task, f.text, f.result);
  }
  progress.end();

  out.saved = store.saved();
  out.failed = store.failed();
  const size_t good = out.saved - out.failed;
  if (!fatal.empty())
    throw tx::Error(fatal_status, fatal + "; " + std::to_string(out.saved) + " of " + std::to_string(out.trials) +
                                      " trials are saved in " + store.root +
                                      "; once fixed, continue with 'texplore run --resume " + store.root + "'");
  std::ostream& os = *o.out;
  if (watchdog_fired) {
    // The stuck call came back within the grace: the run still stopped.
    out.stopped = true;
    *o.err << "texplore: " << watchdog_line << ": " << out.saved << " of " << out.trials << " trials saved in "
           << store.root << " (" << saved_trials_text(store) << "); continue with: texplore run --resume "
           << store.root << "\n";
    return out;
  }
  out.interrupted = good < out.trials && stop->load();
  if (out.interrupted) {
    *o.err << "texplore: interrupted: " << out.saved << " of " << out.trials << " trials saved in " << store.root
           << " (" << saved_trials_text(store) << "); continue with: texplore run --resume " << store.root << "\n";
  } else {
    os << learned_table(store);
    if (store.runs.size() == 1 && store.runs[0].rel == ".")
      os << "results: " << store.root << "/episodes.csv, " << store.root << "/summary.json\n";
    else
      os << "results: " << store.root << "/index.json (" << store.runs.size() << " runs, " << out.trials
         << " trials" << (out.failed ? ", " + std::to_string(out.failed) + " failed" : "") << "); plot with: texplore plot "
         << store.root << "\n";
    if (out.failed) *o.err << failed_trials_line(store, out.trials) << "\n";
  }
  return out;
}

}  // namespace

std::vector<RunCheck> check_plan(const SweepPlan& plan, const ExperimentOptions& o) {
  warn_missing_plugin_folders(configs_of(plan), error_lines(o));
  std::vector<RunCheck> checks;
  for (const auto& run : plan.runs) {
    Runtime rt(runtime_options(o));
    checks.push_back({run.name, compose_once(rt, plan, run)});
  }
  return checks;
}

ExperimentOutcome run_experiment(const SweepPlan& plan, const ExperimentOptions& o) {
  warn_missing_plugin_folders(configs_of(plan), error_lines(o));
  Store store;
  store.prepare(plan, o);
  return execute(store, o, store.kept_saved());
}

ExperimentOutcome resume_experiment(const std::string& dir, const ExperimentOptions& o) {
  Store store;
  store.claim_for_resume(dir, error_lines(o));
  std::vector<const Config*> configs;
  for (const auto& r : store.runs) configs.push_back(&r.config);
  warn_missing_plugin_folders(configs, error_lines(o));
  size_t good = 0;
  for (const auto& r : store.runs)
    for (uint32_t t = 0; t < r.config.experiment.trials; ++t) good += r.done(t) ? 1 : 0;
  // Compose every run once, so a plugin that went missing is reported now.
  for (auto& r : store.runs) {
    Runtime rt(runtime_options(o));
    load_config_plugins(rt, r.config);
    Agent agent = compose(rt, r.config, trial_seed(r.config, 0));
    r.outside_plugins = uses_outside_plugins(rt);
    r.isolated = isolated_run(r.config, r.outside_plugins, o);
  }
  // Rewrite what derives from the trials (a kill may have come between a
  // trial file and these).
  for (const auto& r : store.runs) store.write_aggregates(r);
  store.write_index();
  return execute(store, o, good);
}

FolderState inspect_experiment(const std::string& dir) {
  Store store;
  store.load(dir, nullptr);
  FolderState f;
  f.runs = store.runs.size();
  f.trials = store.trials();
  f.saved = store.saved();
  f.failed = store.failed();
  return f;
}

}  // namespace texplore
