texplore_add_plugin(texplore_ee SOURCES texplore_ee.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_texplore_ee SOURCES test_texplore_ee.cpp)
endif()
