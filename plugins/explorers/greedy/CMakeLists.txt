texplore_add_plugin(greedy SOURCES greedy.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_greedy SOURCES test_greedy.cpp)
endif()
