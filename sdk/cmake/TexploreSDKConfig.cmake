# find_package(TexploreSDK) -- headers, texplore_add_plugin(), and the
# conformance suites (TexploreSDK::conformance) for testing a plugin.
include(CMakeFindDependencyMacro)
include(${CMAKE_CURRENT_LIST_DIR}/TexploreSDKTargets.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/TexploreSDKFunctions.cmake)
get_filename_component(_texplore_prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
set(TEXPLORE_EXECUTABLE "${_texplore_prefix}/bin/texplore")
set(TEXPLORE_PLUGIN_DIR "${_texplore_prefix}/lib/texplore/plugins")
if(TARGET TexploreSDK::core)
  find_dependency(yaml-cpp)
  find_dependency(TBB)
  find_dependency(Threads)
endif()
