texplore_add_plugin(delayed_gridworld SOURCES delayed_gridworld.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_delayed_gridworld SOURCES test_delayed_gridworld.cpp)
endif()
