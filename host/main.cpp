// texplore: the command-line host. Loads plugins through the C ABI, composes
// agents from YAML and runs them.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk/error.hpp"

namespace fs = std::filesystem;
using namespace texplore;

namespace {

const char* kMainHelp =
    "usage: texplore <command> [options]\n"
    "\n"
    "Sample-efficient real-time model-based RL (TEXPLORE) with plugins.\n"
    "\n"
    "commands:\n"
    "  run FILE.yaml        run the experiment a YAML file composes\n"
    "  check FILE.yaml      validate the file, load and create every plugin, run nothing\n"
    "  plugins              list every plugin found (kind, name, version, file)\n"
    "  describe NAME        show a plugin's description and parameters\n"
    "\n"
    "Run 'texplore <command> --help' for a command's options.\n"
    "Plugins are searched in the built-in folder, the folders in TEXPLORE_PLUGIN_PATH\n"
    "(colon-separated), folders given with --plugin-path and those an experiment\n"
    "file names under plugins.paths.\n";

const char* kRunHelp =
    "usage: texplore run FILE.yaml [options]\n"
    "\n"
    "Runs every trial of the experiment and writes, under the output folder:\n"
    "  episodes.csv          one row per episode (trial, episode, return, steps, ...)\n"
    "  summary.json          mean and 95% CI of the return per episode across trials\n"
    "  config.resolved.yaml  the configuration with every default filled in\n"
    "\n"
    "options:\n"
    "  --output DIR        override experiment.output\n"
    "  --trials N          override experiment.trials\n"
    "  --episodes N        override experiment.episodes\n"
    "  --seed N            override experiment.seed\n"
    "  --plugin-path DIR   also search DIR for plugins (repeatable)\n"
    "  --quiet             one line per trial instead of one per episode\n"
    "exit status: 0 done, 1 bad input, 2 usage error, 3 some trials failed\n";

const char* kCheckHelp =
    "usage: texplore check FILE.yaml [--plugin-path DIR]...\n"
    "\n"
    "Validates the experiment file, loads every plugin it names and creates\n"
    "each object once with its parameters (so every parameter is checked by\n"
    "the plugin's schema and by the plugin), then exits without running.\n"
    "exit status: 0 valid, 1 invalid, 2 usage error\n";

const char* kPluginsHelp =
    "usage: texplore plugins [--plugin-path DIR]... [--problems]\n"
    "\n"
    "Lists every plugin found: kind, name, version and file.\n"
    "  --problems   also list the libraries that were skipped, with the reason\n";

const char* kDescribeHelp =
    "usage: texplore describe NAME [--plugin-path DIR]...\n"
    "\n"
    "Shows a plugin's kind, version, file, description and every parameter\n"
    "with its type, default, range and meaning.\n";

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  std::vector<std::string> plugin_paths;
  bool help = false, quiet = false, problems = false;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Args parse_args(int argc, char** argv, int first, const std::vector<std::string>& valued) {
  Args a;
  for (int i = first; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--help" || s == "-h") a.help = true;
    else if (s == "--quiet" || s == "-q") a.quiet = true;
    else if (s == "--problems") a.problems = true;
    else if (s == "--plugin-path") {
      if (i + 1 >= argc) throw UsageError("--plugin-path needs a folder");
      a.plugin_paths.push_back(argv[++i]);
    } else if (s.rfind("--", 0) == 0) {
      bool known = false;
      for (const auto& v : valued) known = known || v == s;
      if (!known) throw UsageError("unknown option '" + s + "'");
      if (i + 1 >= argc) throw UsageError(s + " needs a value");
      a.options[s] = argv[++i];
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

uint64_t option_uint(const Args& a, const std::string& key, uint64_t def) {
  auto it = a.options.find(key);
  if (it == a.options.end()) return def;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(it->second.c_str(), &end, 10);
  if (!end || *end || it->second.empty() || it->second[0] == '-')
    throw UsageError(key + " expects a non-negative integer, got '" + it->second + "'");
  return v;
}

Runtime::Options runtime_options(const Args& a) {
  Runtime::Options o;
  o.extra_paths = a.plugin_paths;
  return o;
}

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

int cmd_plugins(const Args& a) {
  if (a.help) {
    std::cout << kPluginsHelp;
    return 0;
  }
  if (!a.positional.empty()) throw UsageError("plugins takes no arguments");
  Runtime rt(runtime_options(a));
  const auto plugins = rt.plugins();
  size_t wname = 4, wver = 7;
  for (const auto& p : plugins) {
    wname = std::max(wname, p.name.size());
    wver = std::max(wver, p.version.size());
  }
  std::cout << std::left << std::setw(9) << "KIND" << std::setw(static_cast<int>(wname) + 2) << "NAME"
            << std::setw(static_cast<int>(wver) + 2) << "VERSION" << "FILE\n";
  for (const auto& p : plugins)
    std::cout << std::left << std::setw(9) << kind_name(p.kind) << std::setw(static_cast<int>(wname) + 2) << p.name
              << std::setw(static_cast<int>(wver) + 2) << p.version << p.file << "\n";
  if (plugins.empty()) {
    std::cout << "(no plugins found; searched:";
    for (const auto& s : rt.search_paths()) std::cout << " " << s;
    std::cout << ")\n";
  }
  if (a.problems)
    for (const auto& p : rt.problems()) std::cout << "skipped: " << p << "\n";
  return 0;
}

int cmd_describe(const Args& a) {
  if (a.help) {
    std::cout << kDescribeHelp;
    return 0;
  }
  if (a.positional.size() != 1) throw UsageError("describe takes one plugin name");
  Runtime rt(runtime_options(a));
  const PluginInfo* p = rt.find(a.positional[0]);
  if (!p) {
    std::string known;
    for (const auto& q : rt.plugins()) known += (known.empty() ? "" : ", ") + q.name;
    throw tx::Error(TX_ERR_NOT_FOUND, "unknown plugin '" + a.positional[0] + "' (known: " + known + ")");
  }
  std::cout << p->name << " (" << kind_name(p->kind) << ", version " << p->version << ")\n"
            << "file: " << p->file << "\n\n"
            << p->description << "\n\nparameters:\n";
  if (p->params.empty()) std::cout << "  (none)\n";
  for (const auto& d : p->params) {
    std::cout << "  " << d.name << " (" << tx::param_type_name(d.type);
    if (d.required) std::cout << ", required";
    else std::cout << ", default " << (d.default_value.empty() ? "\"\"" : d.default_value);
    if (d.has_min || d.has_max) {
      std::ostringstream r;
      r << (d.has_min ? "[" : "(");
      if (d.has_min) r << d.min; else r << "-inf";
      r << ", ";
      if (d.has_max) r << d.max; else r << "inf";
      r << (d.has_max ? "]" : ")");
      std::cout << ", range " << r.str();
    }
    if (!d.choices.empty()) std::cout << ", one of " << d.choices;
    std::cout << ")\n      " << d.description << "\n";
  }
  return 0;
}

Config load_with_overrides(const Args& a) {
  if (a.positional.size() != 1) throw UsageError("expected one experiment file");
  // Options are checked before the file is read: a usage error is not a bad file.
  const uint64_t trials = option_uint(a, "--trials", 0), episodes = option_uint(a, "--episodes", 0);
  const uint64_t seed = option_uint(a, "--seed", 0);
  if ((a.options.count("--trials") && trials == 0) || (a.options.count("--episodes") && episodes == 0))
    throw UsageError("--trials and --episodes must be at least 1");
  Config cfg = load_config(a.positional[0]);
  if (a.options.count("--output")) cfg.experiment.output = a.options.at("--output");
  if (a.options.count("--trials")) cfg.experiment.trials = static_cast<uint32_t>(trials);
  if (a.options.count("--episodes")) cfg.experiment.episodes = static_cast<uint32_t>(episodes);
  if (a.options.count("--seed")) cfg.experiment.seed = seed;
  return cfg;
}

int cmd_check(const Args& a) {
  if (a.help) {
    std::cout << kCheckHelp;
    return 0;
  }
  Config cfg = load_with_overrides(a);
  Runtime rt(runtime_options(a));
  load_config_plugins(rt, cfg);
  Agent agent = compose(rt, cfg, trial_seed(cfg, 0));
  std::cout << cfg.file << ": ok: env " << cfg.env.name << " (" << agent.spec.num_features() << " features, "
            << agent.spec.num_actions() << " actions), model " << cfg.model.name << ", planner "
            << cfg.planner.name << ", explorer " << cfg.explorer.name << "; " << cfg.experiment.trials
            << " trials x " << cfg.experiment.episodes << " episodes -> " << cfg.experiment.output << "\n";
  return 0;
}

int cmd_run(const Args& a) {
  if (a.help) {
    std::cout << kRunHelp;
    return 0;
  }
  Config cfg = load_with_overrides(a);
  Runtime rt(runtime_options(a));
  load_config_plugins(rt, cfg);
  { Agent check = compose(rt, cfg, trial_seed(cfg, 0)); }  // fail before any output is written

  const std::string out = cfg.experiment.output;
  write_file_atomic(out + "/config.resolved.yaml", resolved_config_yaml(cfg, &rt));
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  std::vector<TrialResult> trials;
  std::string csv = episodes_csv_header();
  int failed = 0;
  for (uint32_t t = 0; t < cfg.experiment.trials && !g_stop.load(); ++t) {
    auto on_episode = [&](const EpisodeRecord& r) {
      if (a.quiet) return;
      std::cout << "trial " << t + 1 << "/" << cfg.experiment.trials << " episode " << r.episode + 1 << "/"
                << cfg.experiment.episodes << ": return " << r.episode_return << ", steps " << r.steps
                << ", rollouts " << r.rollouts << ", act p99 " << std::setprecision(3) << r.latency_p99_us
                << " us" << std::setprecision(6) << "\n";
    };
    TrialResult res = run_trial(rt, cfg, t, on_episode, &g_stop);
    for (const auto& e : res.episodes) csv += episode_csv_row(e);
    double sum = 0;
    for (const auto& e : res.episodes) sum += e.episode_return;
    if (res.failed) {
      ++failed;
      std::cerr << "texplore: trial " << t + 1 << " failed after " << res.episodes.size()
                << " episodes: " << res.error << "\n";
    } else {
      std::cout << "trial " << t + 1 << "/" << cfg.experiment.trials << " done: " << res.episodes.size()
                << " episodes, mean return "
                << (res.episodes.empty() ? 0.0 : sum / static_cast<double>(res.episodes.size())) << "\n";
    }
    trials.push_back(std::move(res));
    // Rewritten after every trial, atomically: an interruption loses at most
    // the trial in progress.
    write_file_atomic(out + "/episodes.csv", csv);
    write_file_atomic(out + "/summary.json", summary_json(cfg, trials));
  }
  if (g_stop.load()) {
    std::cerr << "texplore: interrupted; " << trials.size() << " trial(s) written to " << out << "\n";
    return 130;
  }
  std::cout << "results: " << out << "/episodes.csv, " << out << "/summary.json\n";
  return failed ? 3 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kMainHelp;
    return 2;
  }
  const std::string cmd = argv[1];
  try {
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << kMainHelp;
      return 0;
    }
    if (cmd == "--version") {
      std::cout << "texplore 0.1.0 (ABI " << TX_ABI_MAJOR << "." << TX_ABI_MINOR << ")\n";
      return 0;
    }
    if (cmd == "run") return cmd_run(parse_args(argc, argv, 2, {"--output", "--trials", "--episodes", "--seed"}));
    if (cmd == "check") return cmd_check(parse_args(argc, argv, 2, {}));
    if (cmd == "plugins") return cmd_plugins(parse_args(argc, argv, 2, {}));
    if (cmd == "describe") return cmd_describe(parse_args(argc, argv, 2, {}));
    std::cerr << "texplore: unknown command '" << cmd << "'\n" << kMainHelp;
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "texplore " << cmd << ": " << e.what() << " (see 'texplore " << cmd << " --help')\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "texplore: error: " << e.what() << "\n";
    return 1;
  }
}
