# Out-of-tree texplore plugins: the n-state chain walk environment and a
# k-nearest-neighbour learner. Build against an installed SDK (see README.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/texplore/prefix
#   cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.20)
project(texplore_sdk_examples VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Headers, texplore_add_plugin(), TEXPLORE_EXECUTABLE (the installed host),
# TEXPLORE_PLUGIN_DIR (its built-in plugins) and the conformance suites
# (TexploreSDK::conformance).
find_package(TexploreSDK 0.1 REQUIRED)
message(STATUS "examples: TEXPLORE_EXECUTABLE=${TEXPLORE_EXECUTABLE}")
message(STATUS "examples: TEXPLORE_PLUGIN_DIR=${TEXPLORE_PLUGIN_DIR}")

# tx_chain_walk.so and tx_knn_learner.so, each exporting only
# texplore_plugin_entry. Drop them into any folder on the host's plugin path.
set(EXAMPLES_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
# chain_walk's stable id comes from the prefix: com.example.env.chain_walk.
texplore_add_plugin(chain_walk SOURCES chain_walk.cpp OUTPUT_DIRECTORY ${EXAMPLES_PLUGIN_DIR}
  ID_PREFIX com.example)
# knn_learner states its id in its info() (Info::with_id).
texplore_add_plugin(knn_learner SOURCES knn_learner.cpp OUTPUT_DIRECTORY ${EXAMPLES_PLUGIN_DIR})
foreach(plugin chain_walk knn_learner)
  target_compile_options(${plugin} PRIVATE -Wall -Wextra)
  install(TARGETS ${plugin} LIBRARY DESTINATION lib/texplore/plugins)
endforeach()

enable_testing()
# The installed host loads each plugin and shows its description.
add_test(NAME chain_walk.describe
  COMMAND ${TEXPLORE_EXECUTABLE} describe chain_walk --plugin-path ${EXAMPLES_PLUGIN_DIR})
set_tests_properties(chain_walk.describe PROPERTIES ENVIRONMENT "TEXPLORE_PLUGIN_PATH="
  PASS_REGULAR_EXPRESSION "chain_walk \\(env, version 1\\.0\\.0\\)")
add_test(NAME knn_learner.describe
  COMMAND ${TEXPLORE_EXECUTABLE} describe knn_learner --plugin-path ${EXAMPLES_PLUGIN_DIR})
set_tests_properties(knn_learner.describe PROPERTIES ENVIRONMENT "TEXPLORE_PLUGIN_PATH="
  PASS_REGULAR_EXPRESSION "knn_learner \\(learner, version 1\\.0\\.0\\)")

option(EXAMPLES_BUILD_TESTS "Build the conformance and behaviour tests (needs GoogleTest)" ON)
if(EXAMPLES_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(plugin chain_walk knn_learner)
    add_executable(test_${plugin} test_${plugin}.cpp)
    target_link_libraries(test_${plugin} PRIVATE TexploreSDK::conformance GTest::gtest_main)
    target_compile_options(test_${plugin} PRIVATE -Wall -Wextra)
    # The tests load the plugins from EXAMPLES_PLUGIN_DIR, not by linking.
    add_dependencies(test_${plugin} chain_walk knn_learner)
    # The Runtime in the test finds the plugins, and the built-in ones the
    # tests combine them with (tabular_model, random_forest, texplore_model,
    # mountain_car), through TEXPLORE_PLUGIN_PATH.
    gtest_discover_tests(test_${plugin} DISCOVERY_MODE PRE_TEST
      PROPERTIES ENVIRONMENT "TEXPLORE_PLUGIN_PATH=${EXAMPLES_PLUGIN_DIR}:${TEXPLORE_PLUGIN_DIR}")
  endforeach()
endif()
