texplore_add_plugin(random_forest SOURCES random_forest.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_random_forest SOURCES test_random_forest.cpp)
endif()
