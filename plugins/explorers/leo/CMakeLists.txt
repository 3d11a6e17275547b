texplore_add_plugin(leo SOURCES leo.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_leo SOURCES test_leo.cpp)
endif()
