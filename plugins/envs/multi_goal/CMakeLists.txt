texplore_add_plugin(multi_goal SOURCES multi_goal.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_multi_goal SOURCES test_multi_goal.cpp)
endif()
