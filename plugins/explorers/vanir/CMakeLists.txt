texplore_add_plugin(vanir SOURCES vanir.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_vanir SOURCES test_vanir.cpp)
endif()
