# An out-of-tree texplore plugin: the n-state chain walk environment.
# Build against an installed SDK (see README.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/texplore/prefix
#   cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.20)
project(texplore_chain_walk VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Headers, texplore_add_plugin(), TEXPLORE_EXECUTABLE (the installed host),
# TEXPLORE_PLUGIN_DIR (its built-in plugins) and the conformance suites
# (TexploreSDK::conformance).
find_package(TexploreSDK 0.1 REQUIRED)
message(STATUS "chain_walk: TEXPLORE_EXECUTABLE=${TEXPLORE_EXECUTABLE}")
message(STATUS "chain_walk: TEXPLORE_PLUGIN_DIR=${TEXPLORE_PLUGIN_DIR}")

# tx_chain_walk.so, exporting only texplore_plugin_entry. Drop it into any
# folder on the host's plugin path.
set(CHAIN_WALK_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
texplore_add_plugin(chain_walk SOURCES chain_walk.cpp OUTPUT_DIRECTORY ${CHAIN_WALK_PLUGIN_DIR})
target_compile_options(chain_walk PRIVATE -Wall -Wextra)
install(TARGETS chain_walk LIBRARY DESTINATION lib/texplore/plugins)

enable_testing()
# The installed host loads the plugin and shows its description.
add_test(NAME chain_walk.describe
  COMMAND ${TEXPLORE_EXECUTABLE} describe chain_walk --plugin-path ${CHAIN_WALK_PLUGIN_DIR})
set_tests_properties(chain_walk.describe PROPERTIES ENVIRONMENT "TEXPLORE_PLUGIN_PATH="
  PASS_REGULAR_EXPRESSION "chain_walk \\(env, version 1\\.0\\.0\\)")

option(CHAIN_WALK_BUILD_TESTS "Build the conformance test (needs GoogleTest)" ON)
if(CHAIN_WALK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(test_chain_walk test_chain_walk.cpp)
  target_link_libraries(test_chain_walk PRIVATE TexploreSDK::conformance GTest::gtest_main)
  target_compile_options(test_chain_walk PRIVATE -Wall -Wextra)
  add_dependencies(test_chain_walk chain_walk)
  include(GoogleTest)
  # The Runtime in the test finds the plugin, and the built-in model its test
  # runs on the chain, through TEXPLORE_PLUGIN_PATH.
  gtest_discover_tests(test_chain_walk DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "TEXPLORE_PLUGIN_PATH=${CHAIN_WALK_PLUGIN_DIR}:${TEXPLORE_PLUGIN_DIR}")
endif()
