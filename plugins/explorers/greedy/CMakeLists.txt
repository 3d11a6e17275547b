texplore_add_plugin(greedy SOURCES greedy.cpp)
