# The conformance suites, one per plugin kind, shipped with the SDK so a third
# party runs the same checks on its own plugin: texplore/conformance/checks.hpp
# needs only the host library; texplore/conformance.hpp turns them into
# GoogleTest TESTs (link GTest::gtest_main as well).
add_library(texplore_conformance INTERFACE)
add_library(TexploreSDK::conformance ALIAS texplore_conformance)
target_include_directories(texplore_conformance INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(texplore_conformance INTERFACE texplore_host Threads::Threads)
set_target_properties(texplore_conformance PROPERTIES EXPORT_NAME conformance)
install(TARGETS texplore_conformance EXPORT TexploreSDKTargets)
install(DIRECTORY include/texplore DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
