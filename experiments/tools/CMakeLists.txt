# Reference computations the experiments compare against (not plugins).
add_executable(mountain_car_optimum mountain_car_optimum.cpp)
target_link_libraries(mountain_car_optimum PRIVATE texplore_sdk texplore_warnings)
