// rl_msgs/RLAction: The agent's answer to a state-reward: the index of the action to
// take. Topic rl_agent/rl_action.
// Definition (msg/RLAction.msg):
//   int32 action
#pragma once

#include <cstdint>

#include "rl_msgs/message_traits.h"

namespace rl_msgs {

struct RLAction {
  int32_t action = 0;

  using Ptr = boost::shared_ptr<RLAction>;
  using ConstPtr = boost::shared_ptr<const RLAction>;
};

using RLActionPtr = RLAction::Ptr;
using RLActionConstPtr = RLAction::ConstPtr;

}  // namespace rl_msgs

RL_MSGS_DECLARE_TRAITS(RLAction, "b028501ac85c840a01d50342b4cc9b6e", 0xb028501ac85c840aULL, 0x01d50342b4cc9b6eULL,
    "int32 action\n")
RL_MSGS_DECLARE_SERIALIZER(RLAction, stream.next(m.action);)
