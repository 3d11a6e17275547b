texplore_add_plugin(mountain_car SOURCES mountain_car.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_mountain_car SOURCES test_mountain_car.cpp)
endif()
