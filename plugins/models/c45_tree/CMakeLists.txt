texplore_add_plugin(c45_tree SOURCES c45_tree.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_c45_tree SOURCES test_c45_tree.cpp)
endif()
