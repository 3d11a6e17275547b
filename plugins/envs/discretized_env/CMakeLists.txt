texplore_add_plugin(discretized_env SOURCES discretized_env.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_discretized_env SOURCES test_discretized_env.cpp)
endif()
