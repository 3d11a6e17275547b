texplore_add_plugin(taxi SOURCES taxi.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_taxi SOURCES test_taxi.cpp)
endif()
