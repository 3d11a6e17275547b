texplore_add_plugin(m5_tree SOURCES m5_tree.cpp LIBRARIES Eigen3::Eigen)
if(COMMAND texplore_add_test)
  texplore_add_test(test_m5_tree SOURCES test_m5_tree.cpp LIBRARIES Eigen3::Eigen)
endif()
