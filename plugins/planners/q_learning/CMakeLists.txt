texplore_add_plugin(q_learning SOURCES q_learning.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_q_learning SOURCES test_q_learning.cpp)
endif()
