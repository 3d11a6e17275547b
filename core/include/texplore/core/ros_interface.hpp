// The host side of the ROS 1 interface (docs/ros.md): `texplore ros-agent`
// runs an experiment's agent on the ros_env plugin, `texplore ros-serve`
// serves an experiment's environment plugin as a ROS environment node over
// the same five rl_msgs topics. ros_agent_config is always built; the
// server only with TEXPLORE_WITH_ROS and roscpp (texplore_ros).
#pragma once

#include <atomic>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

#include "texplore/core/config.hpp"

namespace texplore {

// `config` with its environment replaced by ros_env, whose parameters are
// the file's `ros:` block (none: its defaults). A file whose env already is
// ros_env is run as it is. Throws tx::Error naming the file and line for a
// file whose env is ros_env and that has a `ros:` block as well.
Config ros_agent_config(const Config& config);

struct RosServeOptions {
  std::string output;  // the folder for episodes.csv and summary.json
  std::vector<std::string> plugin_paths;
  std::atomic<bool>* stop = nullptr;  // set by Ctrl-C: stop after the current step
  std::string node_name = "texplore_env";
  std::ostream* out = &std::cout;
  std::ostream* err = &std::cerr;
};

struct RosServeOutcome {
  size_t trials = 0;    // agents served to the end of their trial
  size_t episodes = 0;  // episodes finished and written
  bool interrupted = false;  // Ctrl-C or ROS shut down
  // 0 done, 130 interrupted.
  int exit_code() const { return interrupted ? 130 : 0; }
};

// Serves the environment of `config` (trial by trial: each agent that
// connects is served one trial of experiment.episodes episodes, its env
// created and reset with the seeds an in-process run uses) until
// experiment.trials trials are done, Ctrl-C or ROS shuts down. Throws
// tx::Error for bad input (no master, an env that is ros_env, an action out
// of range from the agent) after writing what it has.
RosServeOutcome serve_ros_environment(const Config& config, const RosServeOptions& options);

}  // namespace texplore
