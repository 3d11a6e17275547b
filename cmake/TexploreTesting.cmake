# texplore_add_test(NAME SOURCES src... [LIBRARIES lib...])
# A GoogleTest executable linked with the three core libraries (texplore_lab
# brings texplore_run and texplore_host) and the SDK's conformance suites; each TEST becomes its own ctest entry. Plugins are found
# in the build tree's built-in folder, exactly as the installed host finds them.
include(GoogleTest)
option(TEXPLORE_PLUGIN_TESTS "Build the tests in plugins/*/ (off: core/ABI tests only)" ON)
function(texplore_add_test NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;DEPENDS" ${ARGN})
  string(FIND "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/plugins/" in_plugins)
  if(NOT TEXPLORE_PLUGIN_TESTS AND in_plugins EQUAL 0)
    return()
  endif()
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE texplore_lab texplore_conformance texplore_warnings
    GTest::gtest GTest::gmock GTest::gtest_main ${ARG_LIBRARIES})
  add_dependencies(${NAME} texplore_all_plugins ${ARG_DEPENDS})
  gtest_discover_tests(${NAME} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "TEXPLORE_PLUGIN_PATH=" LABELS ${NAME})
endfunction()
