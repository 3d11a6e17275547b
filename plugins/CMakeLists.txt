add_subdirectory(envs)
add_subdirectory(models)
add_subdirectory(planners)
add_subdirectory(explorers)
