# texplore_add_test(NAME SOURCES src... [LIBRARIES lib...])
# A GoogleTest executable linked with the core runtime and the SDK's
# conformance suites; each TEST becomes its own ctest entry. Plugins are found
# in the build tree's built-in folder, exactly as the installed host finds them.
include(GoogleTest)
function(texplore_add_test NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;DEPENDS" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE texplore_core texplore_conformance texplore_warnings
    GTest::gtest GTest::gmock GTest::gtest_main ${ARG_LIBRARIES})
  add_dependencies(${NAME} texplore_all_plugins ${ARG_DEPENDS})
  gtest_discover_tests(${NAME} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "TEXPLORE_PLUGIN_PATH=")
endfunction()
