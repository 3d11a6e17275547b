# The host side, in three libraries whose dependencies point one way:
#
#   texplore_lab  ──>  texplore_run  ──>  texplore_host  ──>  texplore_sdk
#   (experiments)      (an agent run)     (plugins, ABI)      (headers)
#
# All three share core/include/texplore/core; which header belongs to which
# library is listed in docs/architecture.md. No source of a library includes
# a header of a library to its left.

# texplore_host: loader, registry, host services and parameter trees -- what
# a plugin's tests and the conformance suites need, installed as a shared
# library. yaml-cpp, Boost.DLL and libdl stay private: no public header names
# them, so nothing of them reaches a consumer's link line or find_package.
# The fuzz build links it statically into each fuzz target: clang keeps its
# sanitizer runtimes in the executable, so a shared library instrumented by
# it has undefined symbols that -z defs refuses.
if(TEXPLORE_FUZZ_ENABLED)
  set(texplore_host_type STATIC)
else()
  set(texplore_host_type SHARED)
endif()
add_library(texplore_host ${texplore_host_type}
  src/param_tree.cpp
  src/plugin_file_check.cpp
  src/runtime.cpp
)
add_library(TexploreSDK::host ALIAS texplore_host)
target_include_directories(texplore_host PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(texplore_host PRIVATE BOOST_DLL_USE_STD_FS)
target_link_libraries(texplore_host
  PUBLIC texplore_sdk
  PRIVATE $<BUILD_INTERFACE:texplore_warnings> yaml-cpp ${CMAKE_DL_LIBS})
# Fully linked: a call into texplore_run or texplore_lab would fail here.
if(texplore_host_type STREQUAL "SHARED")
  target_link_options(texplore_host PRIVATE "LINKER:-z,defs")
endif()
set_target_properties(texplore_host PROPERTIES EXPORT_NAME host
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
install(TARGETS texplore_host EXPORT TexploreSDKTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/texplore DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# texplore_run: one agent run -- YAML composition, the runner, the sequential
# architecture and RTMBA (on oneTBB).
add_library(texplore_run STATIC
  src/call_board.cpp
  src/config.cpp
  src/compose.cpp
  src/exploration_planning.cpp
  src/runner.cpp
  src/cpu_pinning.cpp
  src/model_accuracy.cpp
  src/model_probability.cpp
  src/sequential_architecture.cpp
  src/rtmba_architecture.cpp
  src/ros_agent_config.cpp
)
target_link_libraries(texplore_run
  PUBLIC texplore_host
  PRIVATE texplore_warnings TBB::tbb Threads::Threads)

# texplore_lab: experiments -- sweeps, parallel and resumable trials, result
# files, progress, plots, summaries, the book's figures, MPI.
add_library(texplore_lab STATIC
  src/results.cpp
  src/sweep.cpp
  src/progress.cpp
  src/experiment.cpp
  src/folder_lock.cpp
  src/result_folder.cpp
  src/plot.cpp
  src/summarize.cpp
  src/welch_test.cpp
  src/model_study.cpp
  src/book.cpp
  src/mpi.cpp
  src/trial_process.cpp
)
target_link_libraries(texplore_lab
  PUBLIC texplore_run
  PRIVATE texplore_warnings yaml-cpp Threads::Threads)
# `texplore reproduce` finds the book's experiments in the source tree too.
target_compile_definitions(texplore_lab PRIVATE
  TEXPLORE_SOURCE_BOOK_DIR="${PROJECT_SOURCE_DIR}/experiments/book")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/book
  DESTINATION ${CMAKE_INSTALL_DATADIR}/texplore/experiments OPTIONAL)

# Experiments at scale: `texplore sweep` distributes trials over MPI ranks
# when OpenMPI (or another MPI) is installed; without it the same commands run
# on one machine. Only texplore_lab, which is not installed, links MPI.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  message(STATUS "texplore: MPI found (${MPI_C_LIBRARIES}): 'texplore sweep' can run under mpirun")
  target_compile_definitions(texplore_lab PRIVATE TEXPLORE_WITH_MPI)
  target_link_libraries(texplore_lab PRIVATE MPI::MPI_C)
else()
  message(STATUS "texplore: MPI not found: 'texplore sweep' runs on one machine only")
endif()
set(TEXPLORE_WITH_MPI ${MPI_C_FOUND} CACHE INTERNAL "texplore_lab was built with MPI")

# texplore_ros: `texplore ros-serve`, an env plugin served as a ROS 1
# environment node (with TEXPLORE_WITH_ROS and roscpp; cmake/TexploreRos.cmake).
if(TEXPLORE_ROS_ENABLED)
  add_library(texplore_ros STATIC src/ros_serve.cpp)
  target_link_libraries(texplore_ros
    PUBLIC texplore_run
    PRIVATE texplore_warnings texplore_rl_msgs Threads::Threads)
endif()
