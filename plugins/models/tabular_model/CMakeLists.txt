texplore_add_plugin(tabular_model SOURCES tabular_model.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_tabular_model SOURCES test_tabular_model.cpp)
endif()
