# Every in-tree plugin gets the stable id org.texplore.<kind>.<name> (Info::id).
set(TEXPLORE_PLUGIN_ID_PREFIX "org.texplore")
add_subdirectory(envs)
add_subdirectory(models)
add_subdirectory(planners)
add_subdirectory(explorers)
