#!/usr/bin/env bash
# Generates the rl_msgs Python classes (with ROS's genpy) into DIR/rl_msgs,
# so that rospy tools outside a catkin workspace know the messages:
#   ros/rl_msgs/make_python.sh /tmp/rl_msgs_py
#   PYTHONPATH=/tmp/rl_msgs_py rostopic echo /rl_env/rl_state_reward
set -euo pipefail
[[ $# == 1 ]] || { echo "usage: $0 DIR" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
out="$1/rl_msgs"
mkdir -p "$out/msg"
for m in "$here"/msg/*.msg; do
  /usr/bin/python3 /usr/lib/genpy/genmsg_py.py -p rl_msgs -o "$out/msg" -Irl_msgs:"$here/msg" "$m"
done
/usr/bin/python3 /usr/lib/genpy/genmsg_py.py --initpy -p rl_msgs -o "$out/msg"
touch "$out/__init__.py"
echo "rl_msgs Python classes in $out (put $1 on PYTHONPATH)"
