#include "texplore/core/ros_interface.hpp"
#include "texplore/sdk/error.hpp"

namespace texplore {

Config ros_agent_config(const Config& config) {
  if (config.env.name == "ros_env") {
    if (config.ros)
      throw tx::Error(TX_ERR_PARAMETER, config.ros->location +
                                            ": ros: the env is ros_env already; give its parameters in env.params "
                                            "or in ros:, not in both");
    return config;
  }
  Config agent = config;
  PluginChoice& env = agent.env;
  env.name = "ros_env";
  env.file.clear();
  if (config.ros) {
    env.params = config.ros;
    env.location = config.ros->location;
  } else {
    auto empty = std::make_shared<ParamNode>();
    empty->type = TX_NODE_MAP;
    empty->location = config.env.location;
    empty->path = "ros";
    env.params = empty;
  }
  env.path = "ros";
  return agent;
}

}  // namespace texplore
