# TEXPLORE_WITH_ROS: the ROS 1 interface of the book's contribution 5 -- the
# rl_msgs messages (ros/rl_msgs), the ros_env plugin and `texplore ros-serve`
# / `ros-agent`. Off by default; when on, roscpp is looked up with pkg-config
# (Debian's libroscpp-dev) and everything ROS is skipped with one line when it
# is missing, so the rest builds and tests as without the option. Sets
# TEXPLORE_ROS_ENABLED and, when on, the interface target texplore_rl_msgs.
option(TEXPLORE_WITH_ROS "Build the ROS interface: ros_env, texplore ros-serve and ros-agent (needs roscpp)" OFF)
set(TEXPLORE_ROS_ENABLED OFF)
if(TEXPLORE_WITH_ROS)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(TEXPLORE_ROSCPP QUIET IMPORTED_TARGET roscpp)
  endif()
  if(TEXPLORE_ROSCPP_FOUND)
    set(TEXPLORE_ROS_ENABLED ON)
    message(STATUS "texplore: ROS found (roscpp ${TEXPLORE_ROSCPP_VERSION}): building ros_env, 'texplore ros-serve' and 'texplore ros-agent'")
    # The messages' C++ side; roscpp's headers come in as system headers.
    add_library(texplore_rl_msgs INTERFACE)
    target_include_directories(texplore_rl_msgs SYSTEM INTERFACE ${PROJECT_SOURCE_DIR}/ros/rl_msgs/include)
    target_link_libraries(texplore_rl_msgs INTERFACE PkgConfig::TEXPLORE_ROSCPP)
  else()
    message(STATUS "texplore: ROS skipped: TEXPLORE_WITH_ROS is on but roscpp was not found (Debian: libroscpp-dev)")
  endif()
else()
  message(STATUS "texplore: ROS interface off (-DTEXPLORE_WITH_ROS=ON builds ros_env, 'texplore ros-serve' and 'ros-agent')")
endif()
