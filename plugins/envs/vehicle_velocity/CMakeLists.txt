texplore_add_plugin(vehicle_velocity SOURCES vehicle_velocity.cpp LIBRARIES Threads::Threads)
if(COMMAND texplore_add_test)
  texplore_add_test(test_vehicle_velocity SOURCES test_vehicle_velocity.cpp)
endif()
