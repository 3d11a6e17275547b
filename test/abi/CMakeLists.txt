# ABI tests.
# (a) abi.h as strict C99 and as strict C++17, with the two layouts compared.
add_library(texplore_abi_c99 STATIC abi_c99.c)
target_include_directories(texplore_abi_c99 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/sdk/include)
set_target_properties(texplore_abi_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
target_compile_options(texplore_abi_c99 PRIVATE -std=c99 -pedantic -Wall -Wextra -Werror)

# (a') The released 1.0 layout, from the frozen header, to compare with.
add_library(texplore_abi10_layout STATIC abi10_layout.c)
target_include_directories(texplore_abi10_layout BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi10)
target_include_directories(texplore_abi10_layout PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(texplore_abi10_layout PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
target_compile_options(texplore_abi10_layout PRIVATE -std=c99 -pedantic -Wall -Wextra -Werror)

texplore_add_test(test_abi_layout SOURCES test_abi_layout.cpp LIBRARIES texplore_abi_c99 texplore_abi10_layout)
target_compile_options(test_abi_layout PRIVATE -pedantic -Wall -Wextra -Werror)

# (c) ABI 1.0 binaries (test/fixtures/abi10, built from the frozen header)
# load and run in this host, alone and mixed with current plugins.
texplore_add_test(test_abi10_compat SOURCES test_abi10_compat.cpp DEPENDS texplore_test_fixtures)
target_compile_definitions(test_abi10_compat PRIVATE
  TX_FIXTURE_ABI10_DIR="${TEXPLORE_FIXTURE_ABI10_DIR}"
  TX_FIXTURE_REFERENCE_DIR="${TEXPLORE_FIXTURE_REFERENCE_DIR}")

# (b) The SDK's example, built out of tree against an installed SDK: installs
# this build tree into a temporary prefix, configures and builds sdk/examples
# with find_package(TexploreSDK), runs its conformance test, and loads the
# plugin with the installed `texplore plugins` / `texplore describe`.
# Needs the whole build (ctest does not build): run it after `cmake --build`.
# Labelled slow (~40 s, mostly compiling), so sanitizer runs can skip it with -LE slow.
set(_tx_oot_flags "")
if(TEXPLORE_SANITIZE)
  set(_tx_oot_flags "-fsanitize=${TEXPLORE_SANITIZE} -fno-omit-frame-pointer")
endif()
add_test(NAME abi.out_of_tree_example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.sh
    --build-tree ${CMAKE_BINARY_DIR}
    --example ${PROJECT_SOURCE_DIR}/sdk/examples
    --work ${CMAKE_CURRENT_BINARY_DIR}/out_of_tree
    --cmake ${CMAKE_COMMAND}
    --ctest ${CMAKE_CTEST_COMMAND}
    --generator ${CMAKE_GENERATOR}
    --cxx ${CMAKE_CXX_COMPILER}
    --flags "${_tx_oot_flags}")
set_tests_properties(abi.out_of_tree_example PROPERTIES TIMEOUT 900 LABELS "out_of_tree;slow"
  ENVIRONMENT "TEXPLORE_PLUGIN_PATH=")

# (d) Drop-in packages: the SDK's package template (sdk/examples/package)
# built out of tree, installed into a prefix of its own and found by the
# installed host with no rebuild (texplore plugins, reproduce --list, a run).
# Labelled slow like (b).
add_test(NAME abi.drop_in_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package.sh
    --build-tree ${CMAKE_BINARY_DIR}
    --package ${PROJECT_SOURCE_DIR}/sdk/examples/package
    --work ${CMAKE_CURRENT_BINARY_DIR}/drop_in_package
    --cmake ${CMAKE_COMMAND}
    --ctest ${CMAKE_CTEST_COMMAND}
    --generator ${CMAKE_GENERATOR}
    --cxx ${CMAKE_CXX_COMPILER}
    --flags "${_tx_oot_flags}")
set_tests_properties(abi.drop_in_package PROPERTIES TIMEOUT 900 LABELS "out_of_tree;slow"
  ENVIRONMENT "TEXPLORE_PLUGIN_PATH=")
