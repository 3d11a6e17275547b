texplore_add_plugin(tabular SOURCES tabular.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_tabular SOURCES test_tabular.cpp)
endif()
