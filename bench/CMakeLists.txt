# benchmarks
find_package(benchmark REQUIRED)
# UCT(λ) rollouts per second on mountain_car with a trained texplore_model.
add_executable(bench_uct bench_uct.cpp)
target_link_libraries(bench_uct PRIVATE texplore_host texplore_warnings benchmark::benchmark)
add_dependencies(bench_uct texplore_all_plugins)
# Forest (c45_tree / m5_tree members) sample, predict, update and copy costs.
add_executable(bench_learners bench_learners.cpp)
target_link_libraries(bench_learners PRIVATE texplore_host texplore_warnings benchmark::benchmark)
add_dependencies(bench_learners texplore_all_plugins)
# The act path's latency (median, p99, max) while rollouts and model swaps run.
add_executable(bench_act_path bench_act_path.cpp)
target_link_libraries(bench_act_path PRIVATE texplore_host texplore_warnings benchmark::benchmark Threads::Threads)
add_dependencies(bench_act_path texplore_all_plugins)
