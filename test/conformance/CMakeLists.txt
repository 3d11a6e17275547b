# The conformance suites run without GoogleTest: `texplore conform` (its CLI
# tests), every built-in plugin through its kind's suite, and a program that
# links only TexploreSDK::conformance.
texplore_add_test(test_conform_cli SOURCES test_conform_cli.cpp DEPENDS texplore texplore_test_fixtures)
target_compile_definitions(test_conform_cli PRIVATE
  TEXPLORE_EXE="$<TARGET_FILE:texplore>"
  TEXPLORE_FIXTURE_REFERENCE_DIR="${TEXPLORE_FIXTURE_REFERENCE_DIR}"
  TEXPLORE_FIXTURE_BROKEN_DIR="${TEXPLORE_FIXTURE_BROKEN_DIR}"
  TEXPLORE_FIXTURE_NONCONFORMING_DIR="${TEXPLORE_FIXTURE_NONCONFORMING_DIR}")

texplore_add_test(test_conformance_all_plugins SOURCES test_all_plugins.cpp)

add_executable(conform_without_gtest conform_without_gtest.cpp)
target_link_libraries(conform_without_gtest PRIVATE texplore_conformance texplore_warnings)
add_dependencies(conform_without_gtest texplore_all_plugins texplore_test_fixtures)
target_compile_definitions(conform_without_gtest PRIVATE
  TEXPLORE_CONFORMANCE_PLUGIN_PATH="${TEXPLORE_FIXTURE_REFERENCE_DIR}")
add_test(NAME conformance.without_gtest COMMAND conform_without_gtest)
set_tests_properties(conformance.without_gtest PROPERTIES ENVIRONMENT "TEXPLORE_PLUGIN_PATH="
  LABELS conform_without_gtest)

texplore_add_test(test_conformance_checks SOURCES test_checks.cpp DEPENDS texplore_test_fixtures)
target_compile_definitions(test_conformance_checks PRIVATE
  TEXPLORE_CONFORMANCE_PLUGIN_PATH="${TEXPLORE_FIXTURE_NONCONFORMING_DIR}:${TEXPLORE_FIXTURE_ABI10_DIR}")
