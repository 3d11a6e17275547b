texplore_add_plugin(fuel_world SOURCES fuel_world.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_fuel_world SOURCES test_fuel_world.cpp)
endif()
