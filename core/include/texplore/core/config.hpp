// YAML composition: one file names the environment, the agent's model,
// planner and explorer with their parameters, the architecture and the
// experiment. Every error names the file, the line and what was expected.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "texplore/core/param_tree.hpp"

namespace texplore {

struct PluginChoice {
  std::string name;
  std::string file;                          // explicit .so path, or ""
  std::shared_ptr<const ParamNode> params;   // the `params:` map (maybe null node)
  std::string location;                      // where it was chosen
  std::string path;                          // e.g. "agent.model"
};

enum class ArchitectureType { sequential, rtmba };

struct ArchitectureConfig {
  ArchitectureType type = ArchitectureType::sequential;
  // Deterministic: a fixed planning budget per step and a virtual clock, so a
  // run repeats bit for bit for its seed. Otherwise planning is timed.
  bool deterministic = true;
  uint64_t rollouts_per_step = 1000;  // planning budget per step (deterministic)
  // Deterministic, an explorer with several objectives (LEO): each objective
  // gets rollouts_per_step (false), or they share it (true), as they share
  // the planning time when timed.
  bool share_objective_rollouts = false;
  // The rollouts each of `objectives` objectives plans per step (deterministic).
  uint64_t rollouts_per_objective(uint32_t objectives) const {
    if (!share_objective_rollouts || objectives <= 1) return rollouts_per_step;
    return (rollouts_per_step + objectives - 1) / objectives;
  }
  double planning_time = 0.1;         // seconds per step (sequential, timed)
  double action_rate_hz = 0;          // rtmba; 0 = the env's natural rate (or 10)
  uint32_t planning_threads = 1;      // rtmba: threads on the planning arena
  double planning_slice = 0.002;      // rtmba: seconds per planning task
  uint32_t cpus = 0;                  // CPUs a trial's threads may use; 0 = any
};

// The ranges experiment.trials, episodes and seed accept, in a file and as
// command-line overrides alike.
struct ExperimentLimits {
  static constexpr uint32_t max_trials = 100000;
  static constexpr uint32_t max_episodes = 100000000;
  static constexpr uint64_t max_seed = uint64_t(1) << 62;
};

// Where the trials of a run execute: each in a child process of its own
// (isolated: a plugin that crashes, exits or hangs ends only its trial), or
// in the texplore process; automatic isolates a run that uses a plugin from
// outside the built-in plugin folder.
enum class Isolation { automatic, isolated, in_process };

// experiment.call_timeout when the file does not set it, in seconds: a
// real-time run is broken long before a call takes 5 s; in deterministic
// mode budgets are rollout counts, and only a call that hangs is caught.
constexpr double kRealTimeCallTimeout = 5;
constexpr double kDeterministicCallTimeout = 600;

struct ExperimentConfig {
  uint32_t trials = 1;
  uint32_t episodes = 10;
  uint32_t max_steps = 0;  // 0 = the env's own cap, else 1000
  uint64_t seed = 1;
  std::string output;      // folder; default results/<name>
  bool seed_experiences = true;
  // Return an episode must reach for "time to threshold" in summary.json
  // (NaN: not reported).
  double threshold = std::numeric_limits<double>::quiet_NaN();
  // Record the (integer) states each episode visits, for heat maps.
  bool record_visits = false;
  // Score the learned model against the env's true model (the book's
  // Fig. 6.8) every `accuracy_every` steps of a trial on `accuracy_samples`
  // state-actions the env draws (0 = off).
  uint32_t accuracy_every = 0;
  uint32_t accuracy_samples = 5000;
  std::string accuracy_location;  // file:line:col of experiment.model_accuracy
  // Record every use of these actions (by name) with the state it was taken
  // in, e.g. the book's Fig. 6.10 counts of PRESS; empty = off.
  std::vector<std::string> record_actions;
  std::vector<std::string> record_actions_locations;  // file:line:col of each name
  Isolation isolate = Isolation::automatic;
  // Seconds one plugin call may take before its trial fails (0: no limit);
  // a plan() call is given its own time budget on top. Set by build_config
  // from the architecture when the file does not say.
  double call_timeout = kDeterministicCallTimeout;
};

// How `texplore plot` draws a run's figures.
struct PlotConfig {
  uint32_t window = 1;              // sliding window (episodes) of learning curves
  std::string title;                // default: the experiment's name
  std::string heatmap_x, heatmap_y; // feature names of the heat map axes ("" = guess)
  uint32_t heatmap_episodes = 50;   // heat maps of the first and the last N episodes
  std::string book_figure;          // e.g. "6.18": the book figure reproduced
  std::string book_result;          // what the book reports, shown beside ours
};

// The `model_study:` block of `texplore model-study` (docs/experiments.md):
// how the data sets are drawn and which training sizes are scored.
struct ModelStudyConfig {
  bool present = false;
  uint32_t data_sets = 10;             // independent data sets (the CI is over them)
  std::vector<uint32_t> train_sizes;   // ascending prefixes of each training set
  uint32_t test_size = 10000;          // held-out experiences per data set
  uint32_t episode_steps = 1000;       // longest episode of the random policy
  uint64_t seed = 1;
};

struct Config {
  std::string file;
  std::string name;
  std::string description;
  std::vector<std::string> plugin_paths;  // resolved relative to the file
  std::vector<std::string> plugin_files;
  PluginChoice env, model, planner, explorer;
  uint32_t history = 0;  // k, the number of past actions the agent keeps
  ArchitectureConfig architecture;
  ExperimentConfig experiment;
  PlotConfig plot;
  // The `ros:` block: parameters of the ros_env that `texplore ros-agent`
  // runs the agent on (docs/ros.md); null when the file has none.
  std::shared_ptr<const ParamNode> ros;
  ModelStudyConfig model_study;
  std::shared_ptr<const ParamNode> root;
};

// Reads and validates the structure of an experiment file (plugin parameters
// are validated later, against each plugin's schema, by `check`/`run`). The
// file may be at most yaml_limits::text_bytes long.
// Throws tx::Error: "FILE:LINE:COL: path: cause".
Config load_config(const std::string& file);
Config parse_config(const std::string& text, const std::string& origin);
// Builds a Config from an already parsed tree (a `sweep:` block in it is
// ignored: texplore/core/sweep.hpp expands it).
Config build_config(std::shared_ptr<const ParamNode> root, const std::string& file);
// Reads a whole text file of at most `max_bytes`; throws tx::Error naming the
// file when it cannot be read, is larger, or is not a regular file (a device
// such as /dev/zero, or a FIFO, is refused without waiting on it).
std::string read_text_file(const std::string& file, const std::string& what,
                           size_t max_bytes = std::numeric_limits<size_t>::max());

class Runtime;
// The configuration as YAML with every default filled in (plugin parameter
// defaults too, when `runtime` knows the plugins). parse_config() of the text
// gives back the same configuration: numbers keep every digit and plugin
// paths are absolute, so a run can be resumed or distributed from it.
std::string resolved_config_yaml(const Config& config, const Runtime* runtime);

}  // namespace texplore
