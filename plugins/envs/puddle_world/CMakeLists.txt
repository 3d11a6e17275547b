texplore_add_plugin(puddle_world SOURCES puddle_world.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_puddle_world SOURCES test_puddle_world.cpp)
endif()
