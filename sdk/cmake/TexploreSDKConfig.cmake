# find_package(TexploreSDK) -- headers (TexploreSDK::sdk), texplore_add_plugin(),
# the host library (TexploreSDK::host, a shared library) and the conformance
# suites (TexploreSDK::conformance) for testing a plugin, plus
#   TEXPLORE_EXECUTABLE   the installed `texplore`
#   TEXPLORE_PLUGIN_DIR   its built-in plugin folder
# The suites' checks (texplore/conformance/checks.hpp) need no test framework;
# their GoogleTest macros (texplore/conformance.hpp) need find_package(GTest)
# and GTest::gtest_main. Configured at install time (configure_package_config_file).
@PACKAGE_INIT@
# Before any find_package(): another package's config may set PACKAGE_PREFIX_DIR.
set_and_check(TEXPLORE_EXECUTABLE "@PACKAGE_CMAKE_INSTALL_BINDIR@/texplore")
set_and_check(TEXPLORE_PLUGIN_DIR "@PACKAGE_TEXPLORE_INSTALL_PLUGINDIR@")
include(CMakeFindDependencyMacro)
# The conformance suites run plugin queries on several threads.
find_dependency(Threads)
include(${CMAKE_CURRENT_LIST_DIR}/TexploreSDKTargets.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/TexploreSDKFunctions.cmake)
check_required_components(TexploreSDK)
