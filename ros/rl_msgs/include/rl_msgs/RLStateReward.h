// rl_msgs/RLStateReward: What the environment sends after each step and at the start of
// an episode: the observed state, the reward of the step that led there and
// whether the state ends the episode. Topic rl_env/rl_state_reward.
// Definition (msg/RLStateReward.msg):
//   float32[] state
//   float32 reward
//   bool terminal
#pragma once

#include <cstdint>
#include <vector>

#include "rl_msgs/message_traits.h"

namespace rl_msgs {

struct RLStateReward {
  std::vector<float> state;
  float reward = 0;
  uint8_t terminal = 0;  // bool: one byte, as ROS stores it

  using Ptr = boost::shared_ptr<RLStateReward>;
  using ConstPtr = boost::shared_ptr<const RLStateReward>;
};

using RLStateRewardPtr = RLStateReward::Ptr;
using RLStateRewardConstPtr = RLStateReward::ConstPtr;

}  // namespace rl_msgs

RL_MSGS_DECLARE_TRAITS(RLStateReward, "d7e0cc8b9cf2889f09d7f096a11a2873", 0xd7e0cc8b9cf2889fULL, 0x09d7f096a11a2873ULL,
    "float32[] state\n"
    "float32 reward\n"
    "bool terminal\n")
RL_MSGS_DECLARE_SERIALIZER(RLStateReward, stream.next(m.state);
                           stream.next(m.reward);
                           stream.next(m.terminal);)
