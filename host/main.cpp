// texplore: the command-line host. Loads plugins through the C ABI, composes
// agents from YAML and runs them. CLI11 parses the command line.
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "texplore/conformance/checks.hpp"
#include "texplore/core/book.hpp"
#include "texplore/core/config.hpp"
#include "texplore/core/experiment.hpp"
#include "texplore/core/mpi.hpp"
#include "texplore/core/model_study.hpp"
#include "texplore/core/plot.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/ros_interface.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/core/summarize.hpp"
#include "texplore/core/sweep.hpp"
#include "texplore/core/trial_process.hpp"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/params.hpp"

namespace fs = std::filesystem;
using namespace texplore;

namespace {

const char* kMainHelp =
    "usage: texplore <command> [options]\n"
    "\n"
    "Sample-efficient real-time model-based RL (TEXPLORE) with plugins.\n"
    "\n"
    "commands:\n"
    "  run FILE.yaml        run every trial of the experiment a YAML file composes\n"
    "  run --resume DIR     continue an interrupted experiment\n"
    "  sweep FILE.yaml      run every run of the file's sweep: block (also under mpirun)\n"
    "  plot DIR             draw reward, cumulative and accuracy curves, heat maps + report.html\n"
    "  summarize DIR        mean return per run over a range of episodes, with 95% CIs\n"
    "  reproduce FIGURE     run one of the book's figures (experiments/book) and plot it\n"
    "  model-study FILE.yaml  score models trained on growing prefixes of fixed data sets\n"
    "  check FILE.yaml      validate the file, load and create every plugin, run nothing\n"
    "  plugins              list every plugin found (kind, name, version, file)\n"
    "  describe NAME        show a plugin's description and parameters\n"
    "  conform PLUGIN       run the conformance suite of a plugin's kind on it\n"
    "  ros-serve FILE.yaml  serve the file's env plugin as a ROS environment node\n"
    "  ros-agent FILE.yaml  run the file's agent as a ROS agent node (on ros_env)\n"
    "\n"
    "Run 'texplore <command> --help' for a command's options.\n"
    "Plugins are searched in the built-in folder, the folders in TEXPLORE_PLUGIN_PATH\n"
    "(colon-separated), folders given with --plugin-path and those an experiment\n"
    "file names under plugins.paths.\n";

const char* kRunHelp =
    "usage: texplore run FILE.yaml [options]\n"
    "       texplore run --resume DIR [--jobs N] [--quiet] [--isolate|--no-isolate]\n"
    "\n"
    "Runs every trial of the experiment, --jobs at a time, each with its own seed\n"
    "stream and its own runtime (in deterministic mode the results equal those of\n"
    "running the trials one by one). A file with a sweep: block runs every run of\n"
    "it, as 'texplore sweep' does. Writes, under the output folder:\n"
    "  index.json            the runs, their sweep settings and how many trials are saved\n"
    "  config.resolved.yaml  the configuration with every default filled in\n"
    "  trials/trial-NNNN.csv each finished trial, saved as soon as it finishes\n"
    "  episodes.csv          one row per episode (trial, episode, return, steps, wall\n"
    "                        time, act latency median/p99/max, rollouts, model updates,\n"
    "                        deadline misses, CPU time, peak memory, model lag)\n"
    "  summary.json          mean and 95% CI of the return per episode, cumulative\n"
    "                        return, time to experiment.threshold, cost\n"
    "(for a sweep, the last four are in one subfolder per run), and ends with a table\n"
    "of each run's first- and last-10-episode mean return (95% CIs) and CPU time.\n"
    "Ctrl-C stops at the next step, keeps every finished trial and prints how to\n"
    "resume; a second Ctrl-C (or SIGTERM) stops at once, even a stuck plugin call.\n"
    "--resume DIR then runs only the trials not saved yet (and failed ones).\n"
    "A trial may run in a process of its own (--isolate; the default when a plugin\n"
    "from outside the built-in folder is used): a plugin that crashes, exits or\n"
    "hangs then fails only its trial, with the cause in its record.\n"
    "\n"
    "options:\n"
    "  --output DIR        override experiment.output\n"
    "  --trials N          override experiment.trials\n"
    "  --episodes N        override experiment.episodes\n"
    "  --seed N            override experiment.seed\n"
    "  --jobs N            trials run at once (default: the cores)\n"
    "  --resume DIR        continue the experiment in DIR (no FILE)\n"
    "  --run NAME          of a file with a sweep: block, run only the run NAME, or\n"
    "                      every run of the variant NAME (repeatable); into a folder\n"
    "                      holding this experiment, finished, it replaces those runs\n"
    "                      and keeps the others as they are\n"
    "  --plugin-path DIR   also search DIR for plugins (repeatable)\n"
    "  --quiet             one line per trial instead of a live display or one line\n"
    "                      per episode (the display is live on a terminal only)\n"
    "  --isolate           run each trial in a process of its own (experiment.isolate)\n"
    "  --no-isolate        run every trial in this process, even with outside plugins\n"
    "exit status: 0 done, 1 bad input or a write failed, 2 usage error,\n"
    "             3 some trials failed (or a stuck call stopped the run), 130 interrupted\n";

const char* kSweepHelp =
    "usage: texplore sweep FILE.yaml [options]     (options as 'texplore run')\n"
    "       texplore sweep --list FILE.yaml\n"
    "       mpirun -np N texplore sweep FILE.yaml  (many processes or machines)\n"
    "\n"
    "Expands the file's sweep: block into runs and runs all their trials:\n"
    "  sweep:\n"
    "    grid:                           # every combination\n"
    "      agent.model.params.trees: [1, 5, 10]\n"
    "      env.params.stochastic: [true, false]\n"
    "    variants:                       # named settings, crossed with the grid\n"
    "      - {name: texplore, set: {agent.model.name: texplore_model}}\n"
    "      - {name: rmax, set: {agent.model: {name: tabular_model}}}\n"
    "Paths address the YAML tree; a path through a key the file lacks is an error\n"
    "naming the sweep line, and every run is composed once before anything runs.\n"
    "Runs are named from their settings (e.g. rmax,trees=5) and get one subfolder\n"
    "each under the output folder, listed in its index.json.\n"
    "Under mpirun, rank 0 hands out trials to every rank and writes all files, in\n"
    "the same layout (see docs/experiments.md for a cluster).\n"
    "\n"
    "options: --output --trials --episodes --seed --jobs --resume --run --plugin-path\n"
    "         --quiet --isolate --no-isolate\n"
    "  --list   print the runs and their settings, run nothing\n";

const char* kPlotHelp =
    "usage: texplore plot DIR [--window N] [--format png|svg|png,svg] [--gnuplot PROGRAM]\n"
    "\n"
    "Draws, from an experiment folder, with gnuplot:\n"
    "  plots/learning_curve.{png,svg}  reward per episode, mean and 95% CI band over\n"
    "                                  trials, after a sliding window (plot.window)\n"
    "  plots/cumulative.{png,svg}      cumulative reward, mean and 95% CI band\n"
    "  plots/heatmap-*.{png,svg}       state visits of the first/last plot.heatmap.episodes\n"
    "                                  episodes, for runs with experiment.record_visits\n"
    "  plots/model_accuracy.{png,svg}  the model's variational distance from the true\n"
    "                                  model against steps, mean and 95% CI band, for\n"
    "                                  runs with experiment.model_accuracy\n"
    "  plots/reward_vs_time.{png,svg}  reward per episode against the mean wall time\n"
    "                                  at each episode's end, log axis, when a run\n"
    "                                  was timed (architecture.deterministic: false)\n"
    "and report.html, which puts them beside each run's configuration. The data\n"
    "and the gnuplot script stay in plots/ for redrawing.\n"
    "  --window N   sliding window in episodes (default: the file's plot.window)\n";

const char* kSummarizeHelp =
    "usage: texplore summarize DIR... [--episodes RANGE] [--against RUN]\n"
    "       texplore summarize DIR... --strategies [--episodes RANGE] [--beta B]\n"
    "                          [--group PREFIX,...]\n"
    "\n"
    "Prints a Markdown table with one row per run of the experiment folders (of\n"
    "several folders, each run named FOLDER/RUN unless the folder is one run): each\n"
    "trial's mean return and steps over the episodes in RANGE, then the mean of\n"
    "those over the trials with its 95% confidence interval (Student t). Trials\n"
    "that stop before the range ends are left out and counted. Runs that measured\n"
    "their model (experiment.model_accuracy) get a second table: the mean\n"
    "variational distance to the env's true model per step, with its 95% CI.\n"
    "  --episodes RANGE   A-B (episodes A to B, from 1), A- (A to the end), A (one\n"
    "                     episode) or last:N (the last N); default 1- (all)\n"
    "  --against RUN      add each run's difference in mean return to the run RUN\n"
    "                     (a name of the table) and the two-sided p of Welch's t-test over\n"
    "                     the trials' mean returns (n/a when undefined: fewer than\n"
    "                     two trials, or no variance in either run)\n"
    "  --strategies       instead, the strategy weights an explorer such as leo learnt\n"
    "                     (strategies.csv), after the last episode of RANGE: per run\n"
    "                     and strategy the mean weight over the trials with its 95%\n"
    "                     CI, and Eq. 23's chance of drawing it (mean, and its range\n"
    "                     over the trials); a last row sums the max:/min: feature\n"
    "                     strategies' chances\n"
    "  --beta B           Eq. 23's beta for that chance (default: the run's\n"
    "                     agent.explorer.params.beta when its explorer is leo; other\n"
    "                     explorers get no chance without --beta)\n"
    "  --group PREFIX,... one more row per run: the chance of a strategy whose name\n"
    "                     starts with one of the prefixes (e.g. vanir_)\n";

const char* kModelStudyHelp =
    "usage: texplore model-study FILE.yaml [--output DIR] [--jobs N] [--plugin-path DIR]\n"
    "\n"
    "The book's model comparison (Section 5.2.1, Figs. 5.7-5.8): the file's runs\n"
    "(one, or its sweep's) are the models; its model_study: block says how many\n"
    "data sets (data_sets), the training sizes (train_sizes, ascending), the held-out\n"
    "experiences per set (test_size), the longest episode (episode_steps) and the seed.\n"
    "Each data set is drawn from the env with the uniform random policy; every model\n"
    "learns the first n training experiences of it for each n and is scored on its\n"
    "test set: the mean Euclidean distance between the predicted next state (the most\n"
    "likely value of an integer feature, the expected value of a continuous one) and\n"
    "the observed one, and the mean |expected - observed reward|. Writes, under the\n"
    "output folder: model_study.csv (every model, data set and size), summary.csv\n"
    "(mean and 95% CI over the data sets), and model_study_{state,reward}.{png,svg}\n"
    "(needs gnuplot); prints the summary.\n"
    "  --output DIR       override experiment.output\n"
    "  --jobs N           (model, data set) pairs at once (default: the cores)\n";

const char* kReproduceHelp =
    "usage: texplore reproduce FIGURE [options]\n"
    "       texplore reproduce --list\n"
    "\n"
    "Runs the experiment of a book figure (experiments/book/<figure>.yaml; FIGURE\n"
    "is e.g. 6.18 or fig6_18) and plots it, as 'texplore sweep' then 'texplore plot'.\n"
    "The files' trial counts are scaled down to run in minutes; each says the book's.\n"
    "\n"
    "options: --output --trials --episodes --seed --jobs --run --plugin-path --quiet\n"
    "         --isolate --no-isolate (as 'texplore run')\n"
    "  --list   list the figures available\n";

const char* kCheckHelp =
    "usage: texplore check FILE.yaml [--plugin-path DIR]... [--run NAME]...\n"
    "\n"
    "Validates the experiment file, loads every plugin it names and creates\n"
    "each object once with its parameters (so every parameter is checked by\n"
    "the plugin's schema and by the plugin), then exits without running.\n"
    "--run NAME checks only those runs of a sweep (as 'texplore run').\n"
    "exit status: 0 valid, 1 invalid, 2 usage error\n";

const char* kPluginsHelp =
    "usage: texplore plugins [--plugin-path DIR]... [--problems]\n"
    "\n"
    "Lists every plugin found: kind, name, version, package (built-in, a drop-in\n"
    "package's name, or - for a loose library) and file, then the packages found.\n"
    "  --problems   also list the libraries that were skipped, with the reason\n";

const char* kDescribeHelp =
    "usage: texplore describe NAME [--plugin-path DIR]...\n"
    "\n"
    "Shows a plugin's kind, version, file, description and every parameter\n"
    "with its type, default, range and meaning.\n";

const char* kConformHelp =
    "usage: texplore conform PLUGIN [options]\n"
    "\n"
    "Runs the conformance suite of the plugin's kind on it -- the checks of\n"
    "texplore/conformance.hpp, without GoogleTest -- and prints one line per check:\n"
    "PASS, SKIP (the check does not apply) or FAIL with the first failure, then a\n"
    "summary. PLUGIN is a plugin library (a path: it holds a '/' or ends in .so;\n"
    "every plugin in it is checked) or the name of a plugin on the search path.\n"
    "Models, planners and explorers are checked in an environment, planners on a\n"
    "model trained in it, learners on integer inputs in [0, 9].\n"
    "\n"
    "options:\n"
    "  --params FILE        the plugin's parameters, a YAML map (default {})\n"
    "  --env NAME           the environment (default two_rooms)\n"
    "  --env-params FILE    its parameters (default {})\n"
    "  --model NAME         the model planners plan on (default tabular_model)\n"
    "  --model-params FILE  its parameters (default {})\n"
    "  --history K          models: past actions in their inputs (default 0)\n"
    "  --inputs N           learners: inputs they are trained on (default 3)\n"
    "  --plugin-path DIR    also search DIR for plugins (repeatable)\n"
    "  --verbose            every failure of a failed check, with its file:line\n"
    "exit status: 0 every check passed or was skipped, 1 a check failed or bad\n"
    "             input, 2 usage error\n";

const char* kRosServeHelp =
    "usage: texplore ros-serve FILE.yaml [options]\n"
    "\n"
    "Serves the experiment's env plugin as a ROS 1 environment node over the book's\n"
    "rl_msgs topics (docs/ros.md): the description on rl_env/rl_env_description\n"
    "(latched), seeds on rl_env/rl_seed, state-rewards on rl_env/rl_state_reward;\n"
    "actions from rl_agent/rl_action, episode ends from rl_agent/rl_experiment_info.\n"
    "Each agent that connects is served one trial of experiment.episodes episodes,\n"
    "with the env seeds an in-process 'texplore run' uses, so the same file run as\n"
    "'texplore ros-agent FILE.yaml' gives the same returns in deterministic mode.\n"
    "It steps once per action, or, for architecture rtmba with deterministic: false,\n"
    "runs in real time (the env's own clock, or architecture.action_rate_hz), the\n"
    "last action held. The file's ros: block gives the namespace. Needs a ROS master\n"
    "(ROS_MASTER_URI). Writes, under the output folder (default: the experiment's\n"
    "output + '-served'):\n"
    "  episodes.csv   one row per served episode: return, steps, how it ended, ticks,\n"
    "                 held ticks (no action in time), act latency over ROS (publish\n"
    "                 of a state-reward to the action's arrival) median/p99/max\n"
    "  summary.json   the counts and every return\n"
    "Stops after experiment.trials trials, on Ctrl-C or when ROS shuts down.\n"
    "\n"
    "options:\n"
    "  --output DIR        the folder for the files above\n"
    "  --trials N          override experiment.trials\n"
    "  --episodes N        override experiment.episodes\n"
    "  --seed N            override experiment.seed\n"
    "  --plugin-path DIR   also search DIR for plugins (repeatable)\n"
    "exit status: 0 done, 1 bad input (no master, an action out of range), 2 usage\n"
    "             error, 130 interrupted (Ctrl-C, ROS shut down)\n";

const char* kRosAgentHelp =
    "usage: texplore ros-agent FILE.yaml [options]\n"
    "\n"
    "Runs the experiment's agent as a ROS 1 agent node: as 'texplore run', with the\n"
    "env replaced by ros_env (the remote environment on the book's rl_msgs topics,\n"
    "docs/ros.md), whose parameters are the file's ros: block (timeout, namespace,\n"
    "discount, integer_states, max_steps, ...; see 'texplore describe ros_env').\n"
    "A file whose env is ros_env already runs as it is. Trials run one at a time\n"
    "(one remote environment). Writes the files 'texplore run' writes; a trial whose\n"
    "environment stops answering fails after ros.timeout seconds with the episodes\n"
    "it finished saved. Needs a ROS master (ROS_MASTER_URI) and an environment node\n"
    "(e.g. 'texplore ros-serve FILE.yaml' in another terminal).\n"
    "\n"
    "options: --output --trials --episodes --seed --plugin-path --quiet (as 'run')\n"
    "exit status: 0 done, 1 bad input, 2 usage error, 3 a trial failed (e.g. the\n"
    "             environment stopped answering), 130 interrupted\n";

// What the command line gave, as CLI11 parsed it.
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  // the valued options given (last one wins)
  std::vector<std::string> plugin_paths;
  std::vector<std::string> run_names;  // --run NAME (repeatable): some runs of a sweep
  bool quiet = false, problems = false, list = false, verbose = false;
  bool isolate = false, no_isolate = false;
  bool strategies = false;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::shared_ptr<CLI::FormatterLambda> help_text(const char* text) {
  return std::make_shared<CLI::FormatterLambda>(
      [text](const CLI::App*, std::string, CLI::AppFormatMode) { return std::string(text); });
}

// The grammar of the command line: every command with its options, and the
// help text `texplore <command> --help` prints. Values are checked by the
// commands, so a bad value gets the same message wherever it appears.
class CommandLine {
 public:
  CommandLine() {
    app_.formatter(help_text(kMainHelp));
    app_.require_subcommand(0, 1);
    app_.add_flag("--version", version_);
    CLI::App* help = app_.add_subcommand("help");
    help->formatter(help_text(kMainHelp));
    help->add_option("command", help_topic_);

    CLI::App* run = command("run", kRunHelp);
    experiment_options(run);
    run_choice(run);
    valued(run, "--resume", "DIR");
    CLI::App* sweep = command("sweep", kSweepHelp);
    experiment_options(sweep);
    run_choice(sweep);
    valued(sweep, "--resume", "DIR");
    sweep->add_flag("--list", args_.list);
    CLI::App* reproduce = command("reproduce", kReproduceHelp);
    experiment_options(reproduce);
    run_choice(reproduce);
    valued(reproduce, "--resume", "DIR");  // refused with a pointer to `run --resume`
    reproduce->add_flag("--list", args_.list);

    CLI::App* plot = command("plot", kPlotHelp);
    valued(plot, "--window", "N");
    valued(plot, "--format", "FORMATS");
    valued(plot, "--gnuplot", "PROGRAM");
    CLI::App* summarize = command("summarize", kSummarizeHelp);
    valued(summarize, "--episodes", "RANGE");
    valued(summarize, "--against", "RUN");
    valued(summarize, "--beta", "B");
    valued(summarize, "--group", "PREFIX,...");
    summarize->add_flag("--strategies", args_.strategies);
    CLI::App* study = command("model-study", kModelStudyHelp);
    valued(study, "--output", "DIR");
    valued(study, "--jobs", "N");
    plugin_path(study);
    CLI::App* check = command("check", kCheckHelp);
    plugin_path(check);
    run_choice(check);
    CLI::App* plugins = command("plugins", kPluginsHelp);
    plugin_path(plugins);
    plugins->add_flag("--problems", args_.problems);
    plugin_path(command("describe", kDescribeHelp));
    CLI::App* conform = command("conform", kConformHelp);
    for (const char* name : {"--params", "--env-params", "--model-params"}) valued(conform, name, "FILE");
    for (const char* name : {"--env", "--model"}) valued(conform, name, "NAME");
    valued(conform, "--history", "K");
    valued(conform, "--inputs", "N");
    plugin_path(conform);
    conform->add_flag("--verbose", args_.verbose);
    experiment_options(command("ros-serve", kRosServeHelp));
    experiment_options(command("ros-agent", kRosAgentHelp));
  }

  // Throws CLI::CallForHelp for --help, another CLI::ParseError for a
  // malformed line, UsageError for an option the command does not have.
  void parse(int argc, char** argv) {
    app_.parse(argc, argv);
    if (const CLI::App* c = selected())
      for (const std::string& arg : c->remaining())
        if (arg != "--") throw UsageError("unknown option '" + arg + "'");
  }

  // The command given ("" when none was recognised).
  std::string command_name() const {
    const CLI::App* c = selected();
    return c ? c->get_name() : "";
  }
  bool version() const { return version_; }
  const Args& args() const { return args_; }
  // The help text of the command given (or the main one).
  std::string help() const { return app_.help(); }
  // What `texplore help [COMMAND]` prints.
  std::string help_topic() const {
    if (help_topic_.empty()) return kMainHelp;
    const auto it = help_texts_.find(help_topic_);
    if (it == help_texts_.end()) throw UsageError("unknown command '" + help_topic_ + "'");
    return it->second;
  }

 private:
  const CLI::App* selected() const {
    const auto chosen = app_.get_subcommands();
    return chosen.empty() ? nullptr : chosen.front();
  }

  CLI::App* command(const char* name, const char* help) {
    CLI::App* c = app_.add_subcommand(name);
    c->formatter(help_text(help));
    help_texts_[name] = help;
    // Unknown options are collected and reported by parse() in our words.
    c->allow_extras();
    c->add_option("arguments", args_.positional);
    return c;
  }

  void valued(CLI::App* c, const std::string& name, const char* value_name) {
    c->add_option_function<std::string>(name, [this, name](const std::string& v) { args_.options[name] = v; })
        ->type_name(value_name)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  }

  void plugin_path(CLI::App* c) {
    c->add_option("--plugin-path", args_.plugin_paths)->type_name("DIR")->allow_extra_args(false);
  }

  void run_choice(CLI::App* c) {
    c->add_option("--run", args_.run_names)->type_name("NAME")->allow_extra_args(false);
  }

  void experiment_options(CLI::App* c) {
    valued(c, "--output", "DIR");
    for (const char* name : {"--trials", "--episodes", "--seed", "--jobs"}) valued(c, name, "N");
    plugin_path(c);
    c->add_flag("-q,--quiet", args_.quiet);
    c->add_flag("--isolate", args_.isolate);
    c->add_flag("--no-isolate", args_.no_isolate);
  }

  CLI::App app_{"texplore"};
  Args args_;
  bool version_ = false;
  std::string help_topic_;
  std::map<std::string, std::string> help_texts_;
};

uint64_t option_uint(const Args& a, const std::string& key, uint64_t def) {
  auto it = a.options.find(key);
  if (it == a.options.end()) return def;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(it->second.c_str(), &end, 10);
  const bool starts_with_digit = !it->second.empty() && std::isdigit(static_cast<unsigned char>(it->second[0]));
  if (!end || *end || !starts_with_digit)
    throw UsageError(key + " expects a non-negative integer, got '" + it->second + "'");
  if (errno == ERANGE) throw UsageError(key + " is too large: '" + it->second + "'");
  return v;
}

// An option's value within [min, max]: the range of the YAML key it
// overrides, so a value is never narrowed (4294967297 trials is not 1).
uint64_t option_in_range(const Args& a, const std::string& key, uint64_t min, uint64_t max) {
  const uint64_t v = option_uint(a, key, min);
  if (a.options.count(key) && (v < min || v > max))
    throw UsageError(key + " must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
                     a.options.at(key));
  return v;
}

// A folder option must name a folder: an empty one would mean '/'.
void require_folder(const Args& a, const std::string& key) {
  if (a.options.count(key) && a.options.at(key).empty()) throw UsageError(key + " expects a folder, got ''");
}

// The loader skips a search folder that does not exist without a word; a
// mistyped --plugin-path would only show as an unknown plugin later.
void warn_missing_plugin_paths(const Args& a) {
  for (const auto& dir : a.plugin_paths) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
      std::cerr << "texplore: warning: --plugin-path '" << dir << "' is not a folder; no plugins are loaded from it\n";
  }
}

Runtime::Options runtime_options(const Args& a) {
  Runtime::Options o;
  o.extra_paths = a.plugin_paths;
  return o;
}

std::atomic<bool> g_stop{false};
std::atomic<bool> g_stop_now{false};
// The output folder of the running experiment, for the last-resort line.
char g_folder[4096] = "";
// A stop at once that the engine has not completed after this long (the
// main thread itself stuck in a plugin, say) ends the process from the
// signal handler: the engine needs about one second.
constexpr unsigned kBackstopSeconds = 3;

void say(const char* text) {
  ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

extern "C" void on_backstop(int) {
  say("texplore: stopped at once; every finished trial is saved");
  if (g_folder[0]) {
    say("; continue with: texplore run --resume ");
    say(g_folder);
  }
  say("\n");
  ::_exit(130);
}

// First Ctrl-C: stop after the current step and save what finished. A
// second one, or SIGTERM, stops at once: trial processes are killed and the
// engine says what is saved within about a second, even when a plugin call
// never returns. A third Ctrl-C quits on the spot. Every file is written
// atomically, so no stop can damage what is saved.
extern "C" void on_signal(int sig) {
  const bool first = !g_stop.exchange(true);
  if (first && sig == SIGINT) {
    say("\ntexplore: stopping after the current step (Ctrl-C again to stop at once)\n");
    return;
  }
  if (g_stop_now.exchange(true)) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  say(sig == SIGTERM ? "\ntexplore: SIGTERM: stopping at once\n" : "\ntexplore: stopping at once\n");
  ::alarm(kBackstopSeconds);
}

void install_signal_handlers(const std::string& folder) {
  std::snprintf(g_folder, sizeof(g_folder), "%s", folder.size() < sizeof(g_folder) ? folder.c_str() : "");
  std::signal(SIGALRM, on_backstop);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

int cmd_plugins(const Args& a) {
  if (!a.positional.empty()) throw UsageError("plugins takes no arguments");
  Runtime rt(runtime_options(a));
  const auto plugins = rt.plugins();
  size_t wname = 4, wver = 7, wpkg = 7;
  for (const auto& p : plugins) {
    wname = std::max(wname, p.name.size());
    wver = std::max(wver, p.version.size());
    wpkg = std::max(wpkg, p.package.empty() ? 1 : p.package.size());
  }
  std::cout << std::left << std::setw(9) << "KIND" << std::setw(static_cast<int>(wname) + 2) << "NAME"
            << std::setw(static_cast<int>(wver) + 2) << "VERSION" << std::setw(static_cast<int>(wpkg) + 2)
            << "PACKAGE" << "FILE\n";
  for (const auto& p : plugins)
    std::cout << std::left << std::setw(9) << kind_name(p.kind) << std::setw(static_cast<int>(wname) + 2) << p.name
              << std::setw(static_cast<int>(wver) + 2) << p.version << std::setw(static_cast<int>(wpkg) + 2)
              << (p.package.empty() ? "-" : p.package) << p.file << "\n";
  const auto packages = rt.packages();
  if (!packages.empty()) {
    std::cout << "\npackages:\n";
    for (const auto& k : packages)
      std::cout << "  " << k.name << " " << k.version << "  " << k.root
                << (k.description.empty() ? "" : "\n    " + k.description) << "\n";
  }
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
  if (a.positional.size() != 1) throw UsageError("describe takes one plugin name");
  Runtime rt(runtime_options(a));
  const PluginInfo* p = rt.find(a.positional[0]);
  if (!p) {
    std::string known;
    for (const auto& q : rt.plugins()) known += (known.empty() ? "" : ", ") + q.name;
    throw tx::Error(TX_ERR_NOT_FOUND, "unknown plugin '" + a.positional[0] + "' (known: " + known + ")");
  }
  std::cout << p->name << " (" << kind_name(p->kind) << ", version " << p->version << ")\n"
            << "file: " << p->file << "\n"
            << "library: " << p->library << ", built for ABI " << p->abi_major << "." << p->abi_minor << "\n";
  if (!p->id.empty()) std::cout << "id: " << p->id << "\n";
  if (!p->features.empty()) {
    std::cout << "features:";
    for (const auto& f : p->features) std::cout << " " << f;
    std::cout << "\n";
  }
  std::cout << "\n" << p->description << "\n\nparameters:\n";
  if (p->params.empty()) std::cout << "  (none)\n";
  for (const auto& d : p->params) {
    std::cout << "  " << d.name << " (" << tx::param_type_name(d.type);
    if (d.required) std::cout << ", required";
    else std::cout << ", default " << (d.default_value.empty() ? "\"\"" : d.default_value);
    if (d.has_min || d.has_max) {
      std::ostringstream r;
      r << (d.has_min ? "[" : "(");
      if (d.has_min) r << tx::number_text(d.min); else r << "-inf";
      r << ", ";
      if (d.has_max) r << tx::number_text(d.max); else r << "inf";
      r << (d.has_max ? "]" : ")");
      std::cout << ", range " << r.str();
    }
    if (!d.choices.empty()) std::cout << ", one of " << d.choices;
    std::cout << ")\n      " << d.description << "\n";
  }
  return 0;
}

ExperimentOptions experiment_options(const Args& a) {
  ExperimentOptions o;
  const uint64_t jobs = option_uint(a, "--jobs", 0);
  if (a.options.count("--jobs") && (jobs == 0 || jobs > 4096)) throw UsageError("--jobs must be between 1 and 4096");
  o.jobs = static_cast<unsigned>(jobs);
  require_folder(a, "--output");
  require_folder(a, "--resume");
  // Tests shorten the quiet mode's heartbeat (default 30 s).
  if (const char* h = std::getenv("TEXPLORE_HEARTBEAT_SECONDS")) {
    char* end = nullptr;
    const double s = std::strtod(h, &end);
    if (!end || *end || !(s > 0) || s > 1e6)
      throw UsageError(std::string("TEXPLORE_HEARTBEAT_SECONDS must be a number of seconds > 0, got '") + h + "'");
    o.heartbeat_seconds = s;
  }
  o.quiet = a.quiet;
  o.plugin_paths = a.plugin_paths;
  o.stop = &g_stop;
  o.stop_now = &g_stop_now;
  if (a.isolate && a.no_isolate) throw UsageError("--isolate and --no-isolate exclude each other");
  if (a.isolate) o.isolation = Isolation::isolated;
  if (a.no_isolate) o.isolation = Isolation::in_process;
  o.trial_program = "/proc/self/exe";
  return o;
}

// The plan of FILE with the command line's overrides applied to every run.
SweepPlan plan_with_overrides(const Args& a, const std::string& file) {
  // Options are checked before the file is read: a usage error is not a bad file.
  const uint64_t trials = option_in_range(a, "--trials", 1, ExperimentLimits::max_trials);
  const uint64_t episodes = option_in_range(a, "--episodes", 1, ExperimentLimits::max_episodes);
  const uint64_t seed = option_in_range(a, "--seed", 0, ExperimentLimits::max_seed);
  require_folder(a, "--output");
  SweepPlan plan = load_sweep(file);
  select_runs(plan, a.run_names);
  if (a.options.count("--output")) plan.output = a.options.at("--output");
  for (auto& run : plan.runs) {
    Config& cfg = run.config;
    cfg.experiment.output = plan.is_sweep ? plan.output + "/" + run.name : plan.output;
    if (a.options.count("--trials")) cfg.experiment.trials = static_cast<uint32_t>(trials);
    if (a.options.count("--episodes")) cfg.experiment.episodes = static_cast<uint32_t>(episodes);
    if (a.options.count("--seed")) cfg.experiment.seed = seed;
  }
  return plan;
}

SweepPlan plan_from_args(const Args& a) {
  if (a.positional.size() != 1) throw UsageError("expected one experiment file");
  return plan_with_overrides(a, a.positional[0]);
}

int cmd_check(const Args& a) {
  const SweepPlan plan = plan_from_args(a);
  ExperimentOptions o;
  o.plugin_paths = a.plugin_paths;
  const std::vector<RunCheck> checks = check_plan(plan, o);
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    const Config& cfg = plan.runs[i].config;
    const tx::EnvSpec& spec = checks.at(i).spec;
    std::cout << cfg.file << ": ok: " << (plan.is_sweep ? "run " + checks[i].run + ": " : "") << "env "
              << cfg.env.name << " (" << spec.num_features() << " features, " << spec.num_actions()
              << " actions), model " << cfg.model.name << ", planner " << cfg.planner.name << ", explorer "
              << cfg.explorer.name << "; " << cfg.experiment.trials << " trials x " << cfg.experiment.episodes
              << " episodes -> " << cfg.experiment.output << "\n";
  }
  return 0;
}

int run_or_resume(const Args& a) {
  ExperimentOptions o = experiment_options(a);
  if (a.options.count("--resume")) {
    if (!a.positional.empty()) throw UsageError("--resume DIR takes no experiment file");
    if (!a.run_names.empty())
      throw UsageError("--run cannot be given with --resume (it continues every unfinished run of the folder)");
    for (const char* k : {"--output", "--trials", "--episodes", "--seed"})
      if (a.options.count(k))
        throw UsageError(std::string(k) + " cannot be changed on --resume (the folder's configuration is used)");
    install_signal_handlers(a.options.at("--resume"));
    return resume_experiment(a.options.at("--resume"), o).exit_code();
  }
  const SweepPlan plan = plan_from_args(a);
  install_signal_handlers(plan.output);
  return run_experiment(plan, o).exit_code();
}

int cmd_sweep(const Args& a) {
  if (a.list) {
    const SweepPlan plan = plan_from_args(a);
    for (const auto& run : plan.runs) {
      std::cout << run.config.experiment.output;
      for (const auto& kv : run.assignments) std::cout << "  " << kv.first << "=" << kv.second;
      std::cout << "\n";
    }
    std::cout << plan.runs.size() << " run" << (plan.runs.size() == 1 ? "" : "s") << "\n";
    return 0;
  }
  return run_or_resume(a);
}

PlotOptions plot_options(const Args& a) {
  PlotOptions p;
  const uint64_t w = option_uint(a, "--window", 0);
  if (a.options.count("--window") && (w == 0 || w > 100000)) throw UsageError("--window must be between 1 and 100000");
  p.window = static_cast<uint32_t>(w);
  if (a.options.count("--format")) {
    const std::string f = a.options.at("--format");
    p.png = f.find("png") != std::string::npos;
    p.svg = f.find("svg") != std::string::npos;
    if (!p.png && !p.svg) throw UsageError("--format expects png, svg or png,svg");
  }
  if (a.options.count("--gnuplot")) p.gnuplot = a.options.at("--gnuplot");
  return p;
}

int cmd_plot(const Args& a) {
  if (a.positional.size() != 1) throw UsageError("expected one experiment folder");
  const PlotOptions p = plot_options(a);
  const PlotOutcome out = plot_experiment(a.positional[0], p);
  std::cout << "plots: " << a.positional[0] << "/plots/learning_curve.*, cumulative.*";
  size_t heat = 0;
  for (const auto& f : out.files) heat += f.find("heatmap-") != std::string::npos && f.find(".dat") == std::string::npos;
  if (heat) std::cout << ", " << heat << " heat map images";
  size_t weights = 0;
  for (const auto& f : out.files)
    weights += f.find("/strategy_weights-") != std::string::npos && f.find(".dat") == std::string::npos;
  if (weights) std::cout << ", strategy_weights-NN.* (" << weights << " images)";
  // The figures drawn only when a run has their data.
  for (const char* base : {"model_accuracy", "reward_vs_time"}) {
    const std::string image = std::string("/") + base + ".";
    if (std::any_of(out.files.begin(), out.files.end(),
                    [&](const std::string& f) { return f.find(image) != std::string::npos; }))
      std::cout << ", " << base << ".*";
  }
  std::cout << "\nreport: " << out.report << "\n";
  return 0;
}

int cmd_summarize(const Args& a) {
  if (a.positional.empty()) throw UsageError("expected one or more experiment folders");
  const std::string range = a.options.count("--episodes") ? a.options.at("--episodes") : "1-";
  try {
    parse_episode_range(range);
  } catch (const tx::Error& e) {
    throw UsageError(e.what());
  }
  if (a.strategies) {
    if (a.options.count("--against")) throw UsageError("--against compares returns; it does not go with --strategies");
    double beta = std::nan("");
    if (a.options.count("--beta")) {
      const std::string& text = a.options.at("--beta");
      if (!tx::parse::real(text, beta) || !(beta > 0) || !std::isfinite(beta))
        throw UsageError("--beta '" + text + "': expected a number > 0");
    }
    std::vector<std::string> prefixes;
    if (a.options.count("--group")) {
      std::stringstream list(a.options.at("--group"));
      for (std::string p; std::getline(list, p, ',');) {
        if (p.empty()) throw UsageError("--group '" + a.options.at("--group") + "': an empty prefix");
        prefixes.push_back(p);
      }
      if (prefixes.empty()) throw UsageError("--group: expected one or more prefixes, separated by commas");
    }
    std::cout << strategies_table(summarize_strategies(a.positional, range, beta, prefixes));
    return 0;
  }
  for (const char* only : {"--beta", "--group"})
    if (a.options.count(only)) throw UsageError(std::string(only) + " goes with --strategies");
  std::vector<RunSummary> runs = summarize_experiments(a.positional, range);
  std::string folders;
  for (const std::string& dir : a.positional) folders += (folders.empty() ? "" : ", ") + dir;
  if (a.options.count("--against")) compare_against(runs, a.options.at("--against"), folders);
  std::cout << summary_table(runs);
  for (const std::string& dir : a.positional) {
    const std::string accuracy = model_accuracy_table(dir);
    if (!accuracy.empty()) std::cout << "\n" << accuracy;
  }
  return 0;
}

int cmd_model_study(const Args& a) {
  if (a.positional.size() != 1) throw UsageError("expected one experiment file with a model_study: block");
  require_folder(a, "--output");
  ModelStudyOptions o;
  o.plugin_paths = a.plugin_paths;
  if (a.options.count("--output")) o.output = a.options.at("--output");
  o.jobs = static_cast<unsigned>(option_in_range(a, "--jobs", 1, 1024));
  if (!a.options.count("--jobs")) o.jobs = 0;
  run_model_study(a.positional[0], o);
  return 0;
}

int cmd_reproduce(const Args& a) {
  Runtime packages_rt(runtime_options(a));  // the packages' experiments join the book's
  const auto packages = packages_rt.packages();
  if (a.list) {
    const auto figs = book_figures(packages);
    if (figs.empty()) throw tx::Error(TX_ERR_NOT_FOUND, "no book experiments found (experiments/book)");
    for (const auto& f : figs) std::cout << std::left << std::setw(34) << f.id << " " << f.title << "\n";
    return 0;
  }
  if (a.positional.size() != 1) throw UsageError("expected one figure (see 'texplore reproduce --list')");
  if (a.options.count("--resume")) throw UsageError("use 'texplore run --resume DIR', then 'texplore plot DIR'");
  ExperimentOptions o = experiment_options(a);
  o.keep_folder_lock = true;  // no other process writes the folder while it is plotted
  const BookFigure fig = find_book_figure(a.positional[0], packages);
  if (load_sweep(fig.file).runs.front().config.model_study.present) {  // Figs. 5.7-5.8
    for (const char* k : {"--trials", "--episodes", "--seed"})
      if (a.options.count(k)) throw UsageError(std::string(k) + " does not apply to a model study (" + fig.file + ")");
    std::cout << "texplore: reproducing " << fig.id << " from " << fig.file << " (texplore model-study)\n";
    ModelStudyOptions mo;
    mo.plugin_paths = a.plugin_paths;
    if (a.options.count("--output")) mo.output = a.options.at("--output");
    mo.jobs = o.jobs;
    run_model_study(fig.file, mo);
    return 0;
  }
  const SweepPlan plan = plan_with_overrides(a, fig.file);
  std::cout << "texplore: reproducing " << fig.id << " from " << fig.file << "\n";
  install_signal_handlers(plan.output);
  const ExperimentOutcome out = run_experiment(plan, o);
  if (out.interrupted || out.stopped) return out.exit_code();
  mpi::finalize();  // gnuplot is a child process: not under MPI
  plot_experiment(out.output, PlotOptions{});
  std::cout << "report: " << out.output << "/report.html\n";
  return out.exit_code();
}

namespace conform {

namespace tc = texplore::conformance;

bool names_a_file(const std::string& plugin) {
  return plugin.find('/') != std::string::npos ||
         (plugin.size() > 3 && plugin.compare(plugin.size() - 3, 3, ".so") == 0);
}

// The parameters in FILE (a YAML map or empty), checked before any check runs
// so that a bad file is bad input, not a failed check.
tc::ParamText read_params(const Args& a, const std::string& option) {
  const auto it = a.options.find(option);
  if (it == a.options.end()) return tc::ParamText();
  const std::string& file = it->second;
  std::ifstream in(file);
  if (!in) throw tx::Error(TX_ERR_NOT_FOUND, file + ": cannot read the parameters given with " + option);
  std::stringstream text;
  text << in.rdbuf();
  const auto tree = parse_param_text(text.str(), file);
  if (tree->type != TX_NODE_MAP && tree->type != TX_NODE_NULL)
    throw tx::Error(TX_ERR_PARAMETER, (tree->location.empty() ? file : tree->location) +
                                          ": the parameters must be a YAML map of key: value");
  return tc::ParamText(tree->type == TX_NODE_NULL ? "{}" : text.str(), file);
}

// The plugins PLUGIN stands for: the one of that name, or every plugin of the
// library at that path. Throws on bad input; a library the host refuses is
// returned as `refusal` (it is the plugin failing, not the command line).
std::vector<PluginInfo> subjects_of(const std::string& plugin, std::string& refusal) {
  Runtime& rt = tc::runtime();
  if (!names_a_file(plugin)) {
    if (const PluginInfo* p = rt.find(plugin)) return {*p};
    std::string known;
    for (const auto& q : rt.plugins()) known += (known.empty() ? "" : ", ") + q.name;
    throw tx::Error(TX_ERR_NOT_FOUND, "unknown plugin '" + plugin + "' (known: " + known +
                                          "); give a path to check a library that is not on the search path");
  }
  std::error_code ec;
  if (!fs::is_regular_file(plugin, ec)) throw tx::Error(TX_ERR_NOT_FOUND, plugin + ": no such plugin file");
  try {
    rt.load_file(plugin);
  } catch (const tx::Error& e) {
    refusal = e.what();
    return {};
  }
  const std::string canonical = fs::canonical(plugin, ec).string();
  std::vector<PluginInfo> out;
  for (const auto& p : rt.plugins())
    if (p.file == canonical) out.push_back(p);
  if (out.empty()) throw tx::Error(TX_ERR_NOT_FOUND, plugin + ": the library holds no plugin this host knows");
  return out;
}

// Creates the subject (and what it is checked with) once: parameters its
// schema or the plugin refuses are bad input, reported in one line.
void expect_creatable(tx_kind kind, const tc::Subject& s) {
  tc::CheckResult ignored;
  tc::RecordingReport report(ignored);
  try {
    if (kind == TX_KIND_PLANNER) tc::planner::world(report, s);
    tc::make_instance(report, kind, s);
  } catch (const tc::CheckStopped&) {
    throw tx::Error(TX_ERR_NOT_FOUND, ignored.failures.empty() ? "cannot create " + s.name
                                                                : ignored.failures.front().message);
  }
}

std::string where(const tc::Failure& f) {
  if (f.file.empty()) return "";
  return " (" + fs::path(f.file).filename().string() + ":" + std::to_string(f.line) + ")";
}

void print_result(const tc::CheckResult& r, bool verbose) {
  if (r.failed()) {
    const tc::Failure& first = r.failures.front();
    std::cout << "FAIL " << r.name << ": " << first.message;
    if (r.failure_count > 1) std::cout << " (and " << r.failure_count - 1 << " more)";
    std::cout << "\n";
    if (verbose)
      for (const auto& f : r.failures) std::cout << "       " << f.message << where(f) << "\n";
  } else if (r.skipped()) {
    std::cout << "SKIP " << r.name << ": " << r.skip_reason << "\n";
  } else {
    std::cout << "PASS " << r.name;
    for (const auto& n : r.notes) std::cout << " (note: " << n << ")";
    std::cout << "\n";
  }
  std::cout.flush();
}

struct Tally {
  size_t passed = 0, failed = 0, skipped = 0;
  void add(const tc::CheckResult& r) { (r.failed() ? failed : r.skipped() ? skipped : passed) += 1; }
  std::string text() const {
    return std::to_string(passed + failed + skipped) + " checks: " + std::to_string(passed) + " passed, " +
           std::to_string(failed) + " failed, " + std::to_string(skipped) + " skipped";
  }
};

uint32_t option_count(const Args& a, const std::string& key, uint32_t def, uint32_t lo, uint32_t hi) {
  const uint64_t v = option_uint(a, key, def);
  if (v < lo || v > hi)
    throw UsageError(key + " must be between " + std::to_string(lo) + " and " + std::to_string(hi));
  return static_cast<uint32_t>(v);
}

int run(const Args& a) {
  if (a.positional.size() != 1) throw UsageError("expected one plugin (a .so file or a name)");
  tc::Subject base;
  base.history_length = option_count(a, "--history", 0, 0, 64);
  base.num_inputs = option_count(a, "--inputs", 3, 1, 64);
  if (a.options.count("--env")) base.env = a.options.at("--env");
  if (a.options.count("--model")) base.model = a.options.at("--model");
  base.params = read_params(a, "--params");
  base.env_params = read_params(a, "--env-params");
  base.model_params = read_params(a, "--model-params");
  tc::runtime_options() = runtime_options(a);

  const std::string& plugin = a.positional[0];
  std::string refusal;
  const std::vector<PluginInfo> plugins = subjects_of(plugin, refusal);
  if (!refusal.empty()) {
    std::cout << "conform " << plugin << "\nFAIL Loads: " << refusal << "\n1 check: 0 passed, 1 failed\n";
    return 1;
  }
  for (const auto& p : plugins) {
    tc::Subject s = base;
    s.name = p.name;
    expect_creatable(p.kind, s);
  }
  Tally total;
  for (const auto& p : plugins) {
    tc::Subject s = base;
    s.name = p.name;
    std::cout << "conform " << p.name << " (" << kind_name(p.kind) << " " << p.version << ", ABI " << p.abi_major
              << "." << p.abi_minor << (p.id.empty() ? "" : ", " + p.id) << ") from " << p.file << "\n";
    if (p.kind == TX_KIND_MODEL || p.kind == TX_KIND_PLANNER || p.kind == TX_KIND_EXPLORER)
      std::cout << "  in env " << s.env << (p.kind == TX_KIND_PLANNER ? ", on model " + s.model : "") << "\n";
    Tally tally;
    tc::run_suite(p.kind, s, [&](const tc::CheckResult& r) {
      print_result(r, a.verbose);
      tally.add(r);
      total.add(r);
    });
    std::cout << p.name << ": " << tally.text() << "\n";
  }
  if (plugins.size() > 1) std::cout << plugins.size() << " plugins, " << total.text() << "\n";
  return total.failed == 0 ? 0 : 1;
}

}  // namespace conform

namespace ros_commands {

void require_ros(const std::string& cmd) {
#ifndef TEXPLORE_WITH_ROS
  throw tx::Error(TX_ERR_UNSUPPORTED, "'texplore " + cmd +
                                          "' needs the ROS interface, and this texplore was built without it "
                                          "(configure with -DTEXPLORE_WITH_ROS=ON, roscpp installed; docs/ros.md)");
#else
  (void)cmd;
#endif
}

// The plan of FILE, with the command line's overrides: one run.
SweepPlan single_run(const Args& a, const std::string& cmd) {
  if (a.options.count("--jobs")) throw UsageError("--jobs: " + cmd + " runs one trial at a time (one remote env)");
  SweepPlan plan = plan_from_args(a);
  if (plan.is_sweep || plan.runs.size() != 1)
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, plan.runs.front().config.file + ": " + cmd +
                                                 " runs one experiment; this file has a sweep: block (" +
                                                 std::to_string(plan.runs.size()) + " runs)");
  return plan;
}

int serve(const Args& a) {
  require_ros("ros-serve");
#ifdef TEXPLORE_WITH_ROS
  const SweepPlan plan = single_run(a, "ros-serve");
  const Config& cfg = plan.runs.front().config;
  RosServeOptions o;
  o.output = a.options.count("--output") ? a.options.at("--output") : cfg.experiment.output + "-served";
  o.plugin_paths = a.plugin_paths;
  o.stop = &g_stop;
  install_signal_handlers("");  // nothing to resume: a served env keeps no trials to continue
  return serve_ros_environment(cfg, o).exit_code();
#else
  (void)a;
  return 1;
#endif
}

int agent(const Args& a) {
  require_ros("ros-agent");
  SweepPlan plan = single_run(a, "ros-agent");
  plan.runs.front().config = ros_agent_config(plan.runs.front().config);
  ExperimentOptions o = experiment_options(a);
  o.jobs = 1;
  install_signal_handlers(plan.output);
  return run_experiment(plan, o).exit_code();
}

}  // namespace ros_commands

int run_command(const std::string& cmd, const Args& a) {
  warn_missing_plugin_paths(a);
  if (cmd == "run") return run_or_resume(a);
  if (cmd == "sweep") return cmd_sweep(a);
  if (cmd == "reproduce") return cmd_reproduce(a);
  if (cmd == "plot") return cmd_plot(a);
  if (cmd == "summarize") return cmd_summarize(a);
  if (cmd == "model-study") return cmd_model_study(a);
  if (cmd == "check") return cmd_check(a);
  if (cmd == "plugins") return cmd_plugins(a);
  if (cmd == "conform") return conform::run(a);
  if (cmd == "ros-serve") return ros_commands::serve(a);
  if (cmd == "ros-agent") return ros_commands::agent(a);
  return cmd_describe(a);
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit or a full disk must fail a write with a message, not
  // kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  // A trial process of an isolated run (before MPI: it inherits mpirun's
  // environment, but is no rank).
  if (argc >= 2 && std::strcmp(argv[1], kTrialProcessCommand) == 0) return serve_trial_process(argc, argv);
  struct MpiGuard {
    ~MpiGuard() { mpi::finalize(); }
  } mpi_guard;
  mpi::init_if_launched(&argc, &argv);
  if (argc < 2) {
    std::cerr << kMainHelp;
    return 2;
  }
  CommandLine line;
  if (mpi::active() && mpi::rank() > 0) {
    // The other ranks only compute the trials rank 0 hands out.
    const std::string cmd = argv[1];
    if (cmd != "run" && cmd != "sweep" && cmd != "reproduce") return 0;
    ExperimentOptions o;
    try {
      line.parse(argc, argv);
      o = experiment_options(line.args());
    } catch (const std::exception&) {
      o.stop = &g_stop;  // rank 0 reports the usage error and cancels
    }
    install_signal_handlers("");
    return mpi::serve(o);
  }
  try {
    line.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << line.help();
    return 0;
  } catch (const std::exception& e) {  // CLI::ParseError or UsageError
    mpi::cancel();
    const std::string cmd = line.command_name();
    if (cmd.empty()) {
      std::cerr << "texplore: unknown command '" << argv[1] << "'\n" << kMainHelp;
    } else {
      std::cerr << "texplore " << cmd << ": " << e.what() << " (see 'texplore " << cmd << " --help')\n";
    }
    return 2;
  }
  const std::string cmd = line.command_name();
  if (line.version()) {
    std::cout << "texplore 0.1.0 (ABI " << TX_ABI_MAJOR << "." << TX_ABI_MINOR << ")"
              << (mpi::compiled() ? " with MPI" : "") << "\n";
    return 0;
  }
  if (cmd.empty()) {  // e.g. only "--"
    std::cerr << "texplore: unknown command '" << argv[1] << "'\n" << kMainHelp;
    return 2;
  }
  try {
    if (cmd == "help") {
      std::cout << line.help_topic();
      return 0;
    }
    return run_command(cmd, line.args());
  } catch (const UsageError& e) {
    mpi::cancel();
    std::cerr << "texplore " << cmd << ": " << e.what() << " (see 'texplore " << cmd << " --help')\n";
    return 2;
  } catch (const std::exception& e) {
    mpi::cancel();
    std::cerr << "texplore: error: " << e.what() << "\n";
    return 1;
  }
}
