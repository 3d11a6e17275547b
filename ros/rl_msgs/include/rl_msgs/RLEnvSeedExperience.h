// rl_msgs/RLEnvSeedExperience: One transition the environment gives the agent before
// it acts (the book's seed experiences). Topic rl_env/rl_seed.
// Definition (msg/RLEnvSeedExperience.msg):
//   float32[] from_state
//   int32 action
//   float32[] to_state
//   float32 reward
//   bool terminal
#pragma once

#include <cstdint>
#include <vector>

#include "rl_msgs/message_traits.h"

namespace rl_msgs {

struct RLEnvSeedExperience {
  std::vector<float> from_state;
  int32_t action = 0;
  std::vector<float> to_state;
  float reward = 0;
  uint8_t terminal = 0;  // bool: one byte, as ROS stores it

  using Ptr = boost::shared_ptr<RLEnvSeedExperience>;
  using ConstPtr = boost::shared_ptr<const RLEnvSeedExperience>;
};

using RLEnvSeedExperiencePtr = RLEnvSeedExperience::Ptr;
using RLEnvSeedExperienceConstPtr = RLEnvSeedExperience::ConstPtr;

}  // namespace rl_msgs

RL_MSGS_DECLARE_TRAITS(RLEnvSeedExperience, "e195f7b7c1a41138d96a4af2de05b1b1", 0xe195f7b7c1a41138ULL, 0xd96a4af2de05b1b1ULL,
    "float32[] from_state\n"
    "int32 action\n"
    "float32[] to_state\n"
    "float32 reward\n"
    "bool terminal\n")
RL_MSGS_DECLARE_SERIALIZER(RLEnvSeedExperience, stream.next(m.from_state);
                           stream.next(m.action);
                           stream.next(m.to_state);
                           stream.next(m.reward);
                           stream.next(m.terminal);)
