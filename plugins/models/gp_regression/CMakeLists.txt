texplore_add_plugin(gp_regression SOURCES gp_regression.cpp LIBRARIES Eigen3::Eigen)
if(COMMAND texplore_add_test)
  texplore_add_test(test_gp_regression SOURCES test_gp_regression.cpp)
endif()
