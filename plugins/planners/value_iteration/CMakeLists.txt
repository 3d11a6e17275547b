texplore_add_plugin(value_iteration SOURCES value_iteration.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_value_iteration SOURCES test_value_iteration.cpp)
endif()
