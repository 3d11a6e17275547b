// rl_msgs/RLExperimentInfo: What the agent reports at the end of each episode.
// Topic rl_agent/rl_experiment_info.
// Definition (msg/RLExperimentInfo.msg):
//   int32 episode_number
//   float32 episode_reward
//   int32 number_actions
#pragma once

#include <cstdint>

#include "rl_msgs/message_traits.h"

namespace rl_msgs {

struct RLExperimentInfo {
  int32_t episode_number = 0;
  float episode_reward = 0;
  int32_t number_actions = 0;

  using Ptr = boost::shared_ptr<RLExperimentInfo>;
  using ConstPtr = boost::shared_ptr<const RLExperimentInfo>;
};

using RLExperimentInfoPtr = RLExperimentInfo::Ptr;
using RLExperimentInfoConstPtr = RLExperimentInfo::ConstPtr;

}  // namespace rl_msgs

RL_MSGS_DECLARE_TRAITS(RLExperimentInfo, "df389dab0f017dc2a66e6cedd44b7a1e", 0xdf389dab0f017dc2ULL, 0xa66e6cedd44b7a1eULL,
    "int32 episode_number\n"
    "float32 episode_reward\n"
    "int32 number_actions\n")
RL_MSGS_DECLARE_SERIALIZER(RLExperimentInfo, stream.next(m.episode_number);
                           stream.next(m.episode_reward);
                           stream.next(m.number_actions);)
