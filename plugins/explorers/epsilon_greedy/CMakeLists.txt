texplore_add_plugin(epsilon_greedy SOURCES epsilon_greedy.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_epsilon_greedy SOURCES test_epsilon_greedy.cpp)
endif()
