texplore_add_plugin(dirichlet_model SOURCES dirichlet_model.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_dirichlet_model SOURCES test_dirichlet_model.cpp)
endif()
