set(TEXPLORE_CORE_FIXTURE_DIR ${CMAKE_BINARY_DIR}/test/core-fixtures)
texplore_add_plugin(bad_action_explorer SOURCES fixtures/bad_action_explorer.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_CORE_FIXTURE_DIR})
texplore_add_plugin(slow_model SOURCES fixtures/slow_model.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_CORE_FIXTURE_DIR})
texplore_add_plugin(overlap_checking_explorer SOURCES fixtures/overlap_checking_explorer.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_CORE_FIXTURE_DIR})
texplore_add_plugin(members_model SOURCES fixtures/members_model.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_CORE_FIXTURE_DIR})
texplore_add_plugin(bonus_only_planner SOURCES fixtures/bonus_only_planner.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_CORE_FIXTURE_DIR})
texplore_add_plugin(error_checking_explorer SOURCES fixtures/error_checking_explorer.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_CORE_FIXTURE_DIR})

texplore_add_test(test_core
  SOURCES test_config.cpp test_runtime.cpp test_runner.cpp test_cli.cpp test_rtmba.cpp test_exploration.cpp
  DEPENDS texplore bad_action_explorer slow_model overlap_checking_explorer members_model
  bonus_only_planner error_checking_explorer)
target_compile_definitions(test_core PRIVATE
  TEXPLORE_EXE="$<TARGET_FILE:texplore>"
  TEXPLORE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEXPLORE_CORE_FIXTURE_DIR="${TEXPLORE_CORE_FIXTURE_DIR}")
# The RTMBA tests' own sources use core's internal headers.
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# A stop that the architecture misses hangs its trial: these tests get a
# timeout well above their run time (a few seconds; under a minute with TSan)
# so that a hang fails them. ctest includes this script after the one with
# which gtest_discover_tests adds the tests.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/rtmba_test_timeouts.cmake)
