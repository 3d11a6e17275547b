"""What ROS itself makes of the rl_msgs definitions, for test_rl_msgs.

Usage: msg_reference.py MSG_DIR
For every MSG_DIR/*.msg prints 'md5 TYPE SUM' as ROS's genmsg computes it, then
for each sample message below 'bytes TYPE HEX', its serialization by genpy's
classes generated from the same definition (the wire format rospy sends).
"""
import io
import os
import sys

import genmsg
import genmsg.gentools
import genmsg.msg_loader
import genpy.dynamic

SAMPLES = {
    "RLStateReward": dict(state=[1.5, -2.0], reward=-1.0, terminal=True),
    "RLAction": dict(action=3),
    "RLEnvDescription": dict(num_actions=4, num_states=2, min_state_range=[0, 0], max_state_range=[10, 5],
                             max_reward=0, reward_range=1, stochastic=True, episodic=True, title="two rooms"),
    "RLEnvSeedExperience": dict(from_state=[1, 2], action=1, to_state=[1, 3], reward=-1, terminal=False),
    "RLExperimentInfo": dict(episode_number=7, episode_reward=-42.5, number_actions=43),
}


def main(msg_dir):
    context = genmsg.MsgContext.create_default()
    for file in sorted(os.listdir(msg_dir)):
        if not file.endswith(".msg"):
            continue
        name = file[:-4]
        full = "rl_msgs/" + name
        with open(os.path.join(msg_dir, file)) as f:
            text = f.read()
        spec = genmsg.msg_loader.load_msg_from_string(context, text, full)
        context.register(full, spec)
        print("md5", full, genmsg.gentools.compute_md5(context, spec))
        cls = genpy.dynamic.generate_dynamic(full, text)[full]
        buf = io.BytesIO()
        cls(**SAMPLES[name]).serialize(buf)
        print("bytes", full, buf.getvalue().hex())


if __name__ == "__main__":
    main(sys.argv[1])
