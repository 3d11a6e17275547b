texplore_add_plugin(decorate SOURCES decorate.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_decorate SOURCES test_decorate.cpp)
endif()
