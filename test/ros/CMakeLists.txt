# The ROS interface's tests (built with TEXPLORE_WITH_ROS and roscpp found).
# ROS's own message tools run in the system Python (Debian's python3-genmsg
# and python3-genpy), whatever python3 comes first on PATH.
find_program(TEXPLORE_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TEXPLORE_ROS_PYTHON)
  set(TEXPLORE_ROS_PYTHON python3)
endif()

texplore_add_test(test_rl_msgs SOURCES test_rl_msgs.cpp LIBRARIES texplore_rl_msgs)
target_compile_definitions(test_rl_msgs PRIVATE
  TEXPLORE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEXPLORE_ROS_PYTHON="${TEXPLORE_ROS_PYTHON}")
