texplore_add_plugin(null_model SOURCES null_model.cpp)
