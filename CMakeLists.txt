cmake_minimum_required(VERSION 3.20)
project(texplore VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TEXPLORE_WERROR "Treat warnings as errors in project code" OFF)
option(TEXPLORE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TEXPLORE_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(TEXPLORE_SANITIZE "" CACHE STRING "Sanitizers: empty, 'address,undefined' or 'thread'")
# libFuzzer targets (fuzz/): a build directory of their own configured with
# CC=clang CXX=clang++, in which only they are built (--target texplore_fuzz).
option(TEXPLORE_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang and libFuzzer)" OFF)

# Warnings for project code only (third-party headers come in as SYSTEM).
add_library(texplore_warnings INTERFACE)
target_compile_options(texplore_warnings INTERFACE -Wall -Wextra
  $<$<BOOL:${TEXPLORE_WERROR}>:-Werror>)

if(TEXPLORE_SANITIZE)
  add_compile_options(-fsanitize=${TEXPLORE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TEXPLORE_SANITIZE})
endif()
include(cmake/TexploreFuzz.cmake)
include(cmake/TexploreRos.cmake)

# The build tree mirrors the install tree: bin/texplore finds its built-in
# plugins in ../lib/texplore/plugins in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(TEXPLORE_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/texplore/plugins)

include(GNUInstallDirs)
# Every in-tree plugin adds itself to this target (tests depend on it).
add_custom_target(texplore_all_plugins)
add_subdirectory(sdk)
# In-tree plugins are built with the same function a third party uses.
include(sdk/cmake/TexploreSDKFunctions.cmake)

find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# CLI11 parses the texplore command line (subcommands, options, help).
find_package(CLI11 CONFIG REQUIRED)
if(TEXPLORE_BUILD_TESTS)
  # Before any add_subdirectory: plugin folders register tests too.
  enable_testing()
  find_package(GTest REQUIRED)
  include(cmake/TexploreTesting.cmake)
endif()

add_subdirectory(core)
add_subdirectory(sdk/conformance)
add_subdirectory(host)
add_subdirectory(plugins)
add_subdirectory(experiments/tools)
if(TEXPLORE_FUZZ_ENABLED)
  add_subdirectory(fuzz)
endif()

if(TEXPLORE_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(TEXPLORE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/TexploreSDKConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
# Where the package says the host and the built-in plugins are (the plugin
# folder is fixed: the host looks in <its bin>/../lib/texplore/plugins).
set(TEXPLORE_INSTALL_PLUGINDIR lib/texplore/plugins)
configure_package_config_file(sdk/cmake/TexploreSDKConfig.cmake
  ${CMAKE_BINARY_DIR}/TexploreSDKConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/TexploreSDK
  PATH_VARS CMAKE_INSTALL_BINDIR TEXPLORE_INSTALL_PLUGINDIR)
install(FILES ${CMAKE_BINARY_DIR}/TexploreSDKConfig.cmake sdk/cmake/TexploreSDKFunctions.cmake
  sdk/cmake/texplore_plugin.map ${CMAKE_BINARY_DIR}/TexploreSDKConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/TexploreSDK)
install(EXPORT TexploreSDKTargets NAMESPACE TexploreSDK::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/TexploreSDK)
