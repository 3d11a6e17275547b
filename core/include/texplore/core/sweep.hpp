// Sweeps: a `sweep:` block in an experiment file expands one file into many
// runs, a grid over any parameter path and/or named variants:
//
//   sweep:
//     grid:                                # every combination of the lists
//       agent.model.params.trees: [1, 5, 10]
//       env.params.stochastic: [true, false]
//     variants:                            # each variant sets some paths
//       - {name: texplore, set: {agent.model.name: texplore_model}}
//       - {name: rmax, set: {agent.model: {name: tabular_model}}}
//
// Runs are variants x grid, named readably ("rmax,trees=5,stochastic=true").
// A path must lead through keys the file has (a missing `params` map, or a
// missing top-level `architecture`/`experiment`/`plot` section, is created);
// its last key may be new: the run is validated like a file, and its plugin
// parameters by the plugin's schema when the run is composed.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/core/param_tree.hpp"

namespace texplore {

// The values a sweep's runs may hold in their own copies of what the sweep
// sets (each run copies the values of its variant and grid point), far above
// what a real sweep needs (10000 runs setting a few values each).
inline constexpr size_t sweep_copied_values_limit = 1000000;

struct SweepRun {
  std::string name;  // readable and usable as a folder name
  // The path = value settings that made this run (value as YAML flow text).
  std::vector<std::pair<std::string, std::string>> assignments;
  Config config;
};

struct SweepPlan {
  std::string file;
  std::string name;    // the experiment's name
  std::string output;  // the output folder of the whole experiment
  bool is_sweep = false;
  std::vector<SweepRun> runs;  // exactly one when is_sweep is false
  // Set by select_runs: the plan holds some of the file's runs only, and
  // running it into a folder that holds this experiment replaces those runs
  // there and keeps the others.
  bool partial = false;
  std::vector<std::string> file_runs;  // with partial: every run of the file, in its order
};

// Reads an experiment file and expands its sweep (at most 10000 runs holding
// at most sweep_copied_values_limit copied values). Throws tx::Error naming
// the file, line and path of any problem.
SweepPlan load_sweep(const std::string& file);
SweepPlan parse_sweep(const std::string& text, const std::string& origin);

// Keeps the runs `names` choose (`texplore run --run NAME`), in the file's
// order: a name chooses the run of that name, or every grid point of the
// variant of that name. Throws tx::Error naming the file and the runs it has
// when a name chooses none, or when the file has no sweep.
void select_runs(SweepPlan& plan, const std::vector<std::string>& names);

// A copy of `root` with the node at dotted `path` replaced by (or set to)
// `value`; `value` keeps its own source location, its paths are rewritten.
// Throws tx::ParameterError "<where>: sweep path 'p': cause" when the path
// does not lead through existing maps.
std::shared_ptr<const ParamNode> set_path(const std::shared_ptr<const ParamNode>& root, const std::string& path,
                                          const std::shared_ptr<const ParamNode>& value, const std::string& where);

// Characters outside [A-Za-z0-9._=+,-] become '_'.
std::string safe_name(const std::string& s);

}  // namespace texplore
