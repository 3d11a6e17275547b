texplore_add_plugin(no_trap_room SOURCES no_trap_room.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_no_trap_room SOURCES test_no_trap_room.cpp)
endif()
