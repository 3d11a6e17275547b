texplore_add_plugin(stock_trading SOURCES stock_trading.cpp)
if(COMMAND texplore_add_test)
  texplore_add_test(test_stock_trading SOURCES test_stock_trading.cpp)
endif()
