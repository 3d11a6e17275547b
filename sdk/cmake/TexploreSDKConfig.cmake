# find_package(TexploreSDK) -- headers, texplore_add_plugin(), the host
# library and the conformance suites (TexploreSDK::conformance) for testing a
# plugin. Configured at install time (configure_package_config_file).
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(Threads)
find_dependency(yaml-cpp)
find_dependency(TBB)
# The conformance suites are GoogleTest code; bring GoogleTest when present.
find_package(GTest QUIET)
include(${CMAKE_CURRENT_LIST_DIR}/TexploreSDKTargets.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/TexploreSDKFunctions.cmake)
set(TEXPLORE_EXECUTABLE "@PACKAGE_CMAKE_INSTALL_BINDIR@/texplore")
set(TEXPLORE_PLUGIN_DIR "${PACKAGE_PREFIX_DIR}/lib/texplore/plugins")
