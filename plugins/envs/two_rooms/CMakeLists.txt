texplore_add_plugin(two_rooms SOURCES two_rooms.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_two_rooms SOURCES test_two_rooms.cpp)
endif()
