add_executable(texplore main.cpp)
target_link_libraries(texplore PRIVATE texplore_lab texplore_conformance CLI11::CLI11 texplore_warnings)
if(TEXPLORE_ROS_ENABLED)
  target_link_libraries(texplore PRIVATE texplore_ros)
  target_compile_definitions(texplore PRIVATE TEXPLORE_WITH_ROS)
endif()
# The installed texplore finds libtexplore_host.so next to it, wherever the
# prefix is moved: <prefix>/bin/../lib.
file(RELATIVE_PATH _texplore_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(texplore PROPERTIES INSTALL_RPATH "$ORIGIN/${_texplore_bin_to_lib}")
install(TARGETS texplore RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
