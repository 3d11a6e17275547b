texplore_add_plugin(trap_room SOURCES trap_room.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_trap_room SOURCES test_trap_room.cpp)
endif()
