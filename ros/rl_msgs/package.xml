<?xml version="1.0"?>
<!-- The book's RL interface messages (texplore docs/ros.md). With this folder
     on ROS_PACKAGE_PATH, `rosmsg show rl_msgs/RLStateReward` and
     `rosmsg md5 rl_msgs/RLStateReward` find them; in a catkin workspace the
     usual message_generation builds them for any ROS client. -->
<package format="2">
  <name>rl_msgs</name>
  <version>1.0.0</version>
  <description>Messages between a reinforcement learning agent and its environment: state and reward, action, environment description, seed experiences and per-episode experiment information.</description>
  <maintainer email="texplore@localhost">texplore</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
