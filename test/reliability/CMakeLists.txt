# Reliability under bad input: the limits on YAML text (aliases, nesting,
# size, list length, documents) and the plugin file checks before dlopen,
# through the library and through the texplore executable.
texplore_add_test(test_reliability
  SOURCES test_yaml_limits.cpp test_resolved_round_trip.cpp test_plugin_files.cpp
  DEPENDS texplore)
target_compile_definitions(test_reliability PRIVATE
  TEXPLORE_EXE="$<TARGET_FILE:texplore>"
  TEXPLORE_RELIABILITY_YAML_DIR="${CMAKE_CURRENT_SOURCE_DIR}/yaml"
  TEXPLORE_BUILTIN_PLUGIN_DIR="${TEXPLORE_PLUGIN_OUTPUT_DIR}")
# A hang (an unbounded expansion, a read that never ends) fails by timeout.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/timeouts.cmake)
