# Reference computations the experiments compare against (not plugins).
add_executable(mountain_car_optimum mountain_car_optimum.cpp)
target_link_libraries(mountain_car_optimum PRIVATE texplore_sdk texplore_warnings)
add_executable(vehicle_velocity_optimum vehicle_velocity_optimum.cpp)
target_link_libraries(vehicle_velocity_optimum PRIVATE texplore_host texplore_warnings)
add_dependencies(vehicle_velocity_optimum texplore_all_plugins)  # it loads the env plugin at run time
