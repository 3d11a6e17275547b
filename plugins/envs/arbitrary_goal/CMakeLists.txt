texplore_add_plugin(arbitrary_goal SOURCES arbitrary_goal.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_arbitrary_goal SOURCES test_arbitrary_goal.cpp)
endif()
