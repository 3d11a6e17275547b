texplore_add_plugin(texplore_model SOURCES texplore_model.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_texplore_model SOURCES test_texplore_model.cpp)
endif()
