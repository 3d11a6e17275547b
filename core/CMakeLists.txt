add_library(texplore_core STATIC
  src/param_tree.cpp
  src/runtime.cpp
  src/config.cpp
  src/compose.cpp
  src/runner.cpp
  src/sequential_architecture.cpp
  src/rtmba_architecture.cpp
  src/results.cpp
)
add_library(TexploreSDK::core ALIAS texplore_core)
target_include_directories(texplore_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(texplore_core PRIVATE BOOST_DLL_USE_STD_FS)
target_link_libraries(texplore_core
  PUBLIC texplore_sdk yaml-cpp TBB::tbb Threads::Threads
  PRIVATE $<BUILD_INTERFACE:texplore_warnings> ${CMAKE_DL_LIBS})
set_target_properties(texplore_core PROPERTIES EXPORT_NAME core)
install(TARGETS texplore_core EXPORT TexploreSDKTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/texplore DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
