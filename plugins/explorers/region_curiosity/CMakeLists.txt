texplore_add_plugin(region_curiosity SOURCES region_curiosity.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_region_curiosity SOURCES test_region_curiosity.cpp)
endif()
