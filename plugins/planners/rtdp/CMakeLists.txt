texplore_add_plugin(rtdp SOURCES rtdp.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_rtdp SOURCES test_rtdp.cpp)
endif()
