texplore_add_plugin(fitted_r_max SOURCES fitted_r_max.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_fitted_r_max SOURCES test_fitted_r_max.cpp)
endif()
