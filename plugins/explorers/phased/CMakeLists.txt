texplore_add_plugin(phased SOURCES phased.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_phased SOURCES test_phased.cpp)
endif()
