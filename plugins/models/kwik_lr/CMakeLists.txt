texplore_add_plugin(kwik_lr SOURCES kwik_lr.cpp LIBRARIES Eigen3::Eigen)
if(COMMAND texplore_add_test)
  texplore_add_test(test_kwik_lr SOURCES test_kwik_lr.cpp)
endif()
