texplore_add_plugin(variance_bonus SOURCES variance_bonus.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_variance_bonus SOURCES test_variance_bonus.cpp)
endif()
