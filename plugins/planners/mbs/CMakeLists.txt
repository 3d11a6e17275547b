texplore_add_plugin(mbs SOURCES mbs.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_mbs SOURCES test_mbs.cpp)
endif()
