# The SDK proper is header-only: abi.h (C99) and sdk.hpp (C++17).
add_library(texplore_sdk INTERFACE)
add_library(TexploreSDK::sdk ALIAS texplore_sdk)
target_include_directories(texplore_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(texplore_sdk INTERFACE cxx_std_17)
set_target_properties(texplore_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS texplore_sdk EXPORT TexploreSDKTargets)
install(DIRECTORY include/texplore DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
