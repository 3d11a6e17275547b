texplore_add_plugin(four_rooms SOURCES four_rooms.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_four_rooms SOURCES test_four_rooms.cpp)
endif()
