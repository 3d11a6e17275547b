# Only with TEXPLORE_WITH_ROS and roscpp found (plugins/envs/CMakeLists.txt).
# -z nodelete: the process's ROS node lives in roscpp, which must not be
# unloaded with the plugin while its threads run.
texplore_add_plugin(ros_env SOURCES ros_env.cpp LIBRARIES texplore_rl_msgs)
target_link_options(ros_env PRIVATE "LINKER:-z,nodelete")
