texplore_add_plugin(sensor_goal SOURCES sensor_goal.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_sensor_goal SOURCES test_sensor_goal.cpp)
endif()
