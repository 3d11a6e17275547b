# One line per plugin folder.
add_subdirectory(tabular_model)
add_subdirectory(texplore_model)
add_subdirectory(c45_tree)
add_subdirectory(tabular)
add_subdirectory(kwik_lr)
add_subdirectory(gp_regression)
add_subdirectory(m5_tree)
add_subdirectory(random_forest)
