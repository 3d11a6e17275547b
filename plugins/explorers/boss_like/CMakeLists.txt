texplore_add_plugin(boss_like SOURCES boss_like.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_boss_like SOURCES test_boss_like.cpp)
endif()
