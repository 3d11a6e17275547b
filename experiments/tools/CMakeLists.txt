# Reference computations the experiments compare against (not plugins).
add_executable(mountain_car_optimum mountain_car_optimum.cpp)
target_link_libraries(mountain_car_optimum PRIVATE texplore_sdk texplore_warnings)
add_executable(vehicle_velocity_optimum vehicle_velocity_optimum.cpp)
target_link_libraries(vehicle_velocity_optimum PRIVATE texplore_host texplore_warnings)
add_dependencies(vehicle_velocity_optimum texplore_all_plugins)  # it loads the env plugin at run time
add_executable(penalty_kick_scoring penalty_kick_scoring.cpp)
target_link_libraries(penalty_kick_scoring PRIVATE texplore_warnings)

# Study plugins: tools for experiments, built into their own folder so that
# the host loads them only when asked (--plugin-path build/lib/texplore/study-plugins).
# FIXTURE: not part of the built-in set and not installed. Each NAME lives in
# NAME/NAME.cpp with its test in NAME/test_NAME.cpp.
set(TEXPLORE_STUDY_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/texplore/study-plugins)
function(texplore_add_study_plugin NAME)
  texplore_add_plugin(${NAME} SOURCES ${NAME}/${NAME}.cpp OUTPUT_DIRECTORY ${TEXPLORE_STUDY_PLUGIN_DIR} FIXTURE)
  if(COMMAND texplore_add_test)
    texplore_add_test(test_${NAME} SOURCES ${NAME}/test_${NAME}.cpp DEPENDS ${NAME})
    target_compile_definitions(test_${NAME} PRIVATE TEXPLORE_STUDY_PLUGIN_DIR="${TEXPLORE_STUDY_PLUGIN_DIR}")
  endif()
endfunction()
texplore_add_study_plugin(mountain_car_dynamics)
texplore_add_study_plugin(cart_pole_dynamics)
