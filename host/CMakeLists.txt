add_executable(texplore main.cpp)
target_link_libraries(texplore PRIVATE texplore_core texplore_warnings)
install(TARGETS texplore RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
