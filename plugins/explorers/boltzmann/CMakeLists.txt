texplore_add_plugin(boltzmann SOURCES boltzmann.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_boltzmann SOURCES test_boltzmann.cpp)
endif()
