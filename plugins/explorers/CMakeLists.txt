# One line per plugin folder.
add_subdirectory(greedy)
add_subdirectory(epsilon_greedy)
add_subdirectory(boltzmann)
add_subdirectory(variance_bonus)
add_subdirectory(vanir)
add_subdirectory(texplore_ee)
add_subdirectory(bayesian_dp_like)
add_subdirectory(boss_like)
