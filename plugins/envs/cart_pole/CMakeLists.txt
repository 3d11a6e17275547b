texplore_add_plugin(cart_pole SOURCES cart_pole.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_cart_pole SOURCES test_cart_pole.cpp)
endif()
