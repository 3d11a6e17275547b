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
set(TEXPLORE_STUDY_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/texplore/study-plugins)
# FIXTURE: not part of the built-in set and not installed.
texplore_add_plugin(mountain_car_dynamics SOURCES mountain_car_dynamics/mountain_car_dynamics.cpp
  OUTPUT_DIRECTORY ${TEXPLORE_STUDY_PLUGIN_DIR} FIXTURE)
if(COMMAND texplore_add_test)
  texplore_add_test(test_mountain_car_dynamics SOURCES mountain_car_dynamics/test_mountain_car_dynamics.cpp
    DEPENDS mountain_car_dynamics)
  target_compile_definitions(test_mountain_car_dynamics PRIVATE
    TEXPLORE_STUDY_PLUGIN_DIR="${TEXPLORE_STUDY_PLUGIN_DIR}")
endif()
texplore_add_plugin(cart_pole_dynamics SOURCES cart_pole_dynamics/cart_pole_dynamics.cpp
  OUTPUT_DIRECTORY ${TEXPLORE_STUDY_PLUGIN_DIR} FIXTURE)
if(COMMAND texplore_add_test)
  texplore_add_test(test_cart_pole_dynamics SOURCES cart_pole_dynamics/test_cart_pole_dynamics.cpp
    DEPENDS cart_pole_dynamics)
  target_compile_definitions(test_cart_pole_dynamics PRIVATE
    TEXPLORE_STUDY_PLUGIN_DIR="${TEXPLORE_STUDY_PLUGIN_DIR}")
endif()
