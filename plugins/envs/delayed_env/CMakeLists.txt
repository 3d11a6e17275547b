texplore_add_plugin(delayed_env SOURCES delayed_env.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_delayed_env SOURCES test_delayed_env.cpp)
endif()
