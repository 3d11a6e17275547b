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

# The round trips and faults start their own rosmaster (Debian's
# python3-rosmaster) on a free localhost port and run the texplore executable.
set(TEXPLORE_ROS_TEST_DEFINITIONS
  TEXPLORE_EXE="$<TARGET_FILE:texplore>"
  TEXPLORE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
texplore_add_test(test_ros_round_trip SOURCES test_ros_round_trip.cpp DEPENDS texplore)
target_compile_definitions(test_ros_round_trip PRIVATE ${TEXPLORE_ROS_TEST_DEFINITIONS})
texplore_add_test(test_ros_faults SOURCES test_ros_env_faults.cpp test_ros_serve_faults.cpp test_ros_cli.cpp
  LIBRARIES texplore_rl_msgs DEPENDS texplore)
target_compile_definitions(test_ros_faults PRIVATE ${TEXPLORE_ROS_TEST_DEFINITIONS})
