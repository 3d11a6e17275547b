texplore_add_plugin(uct_planner SOURCES uct_planner.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_uct_planner SOURCES test_uct_planner.cpp)
endif()
