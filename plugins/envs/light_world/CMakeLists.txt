texplore_add_plugin(light_world SOURCES light_world.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_light_world SOURCES test_light_world.cpp)
endif()
