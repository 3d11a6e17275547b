texplore_add_plugin(penalty_kick SOURCES penalty_kick.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_penalty_kick SOURCES test_penalty_kick.cpp)
endif()
