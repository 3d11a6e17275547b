texplore_add_plugin(bayesian_dp_like SOURCES bayesian_dp_like.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_bayesian_dp_like SOURCES test_bayesian_dp_like.cpp)
endif()
