# One line per plugin folder.
add_subdirectory(value_iteration)
add_subdirectory(uct_planner)
add_subdirectory(q_learning)
add_subdirectory(rtdp)
add_subdirectory(mbs)
