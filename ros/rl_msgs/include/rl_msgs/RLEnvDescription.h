// rl_msgs/RLEnvDescription: The environment as an agent must know it before acting:
// sizes, state ranges, the largest reward and the reward range. Topic
// rl_env/rl_env_description, latched.
// Definition (msg/RLEnvDescription.msg):
//   float32 num_actions
//   float32 num_states
//   float32[] min_state_range
//   float32[] max_state_range
//   float32 max_reward
//   float32 reward_range
//   bool stochastic
//   bool episodic
//   string title
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rl_msgs/message_traits.h"

namespace rl_msgs {

struct RLEnvDescription {
  float num_actions = 0;
  float num_states = 0;
  std::vector<float> min_state_range;
  std::vector<float> max_state_range;
  float max_reward = 0;
  float reward_range = 0;
  uint8_t stochastic = 0;  // bool: one byte, as ROS stores it
  uint8_t episodic = 0;  // bool: one byte, as ROS stores it
  std::string title;

  using Ptr = boost::shared_ptr<RLEnvDescription>;
  using ConstPtr = boost::shared_ptr<const RLEnvDescription>;
};

using RLEnvDescriptionPtr = RLEnvDescription::Ptr;
using RLEnvDescriptionConstPtr = RLEnvDescription::ConstPtr;

}  // namespace rl_msgs

RL_MSGS_DECLARE_TRAITS(RLEnvDescription, "41ee0d621b8031a958ff6d1f587a3860", 0x41ee0d621b8031a9ULL, 0x58ff6d1f587a3860ULL,
    "float32 num_actions\n"
    "float32 num_states\n"
    "float32[] min_state_range\n"
    "float32[] max_state_range\n"
    "float32 max_reward\n"
    "float32 reward_range\n"
    "bool stochastic\n"
    "bool episodic\n"
    "string title\n")
RL_MSGS_DECLARE_SERIALIZER(RLEnvDescription, stream.next(m.num_actions);
                           stream.next(m.num_states);
                           stream.next(m.min_state_range);
                           stream.next(m.max_state_range);
                           stream.next(m.max_reward);
                           stream.next(m.reward_range);
                           stream.next(m.stochastic);
                           stream.next(m.episodic);
                           stream.next(m.title);)
