# A complete drop-in package: two environments (Acrobot and pendulum
# swing-up), experiment files that run TEXPLORE on them, and their docs.
# Copy this folder to start your own. Build and install against an installed
# texplore (docs/plugin-guide.md, "Drop-in packages"):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/texplore/prefix
#   cmake --build build
#   cmake --install build --prefix /path/to/texplore/prefix   # or any prefix
cmake_minimum_required(VERSION 3.20)
project(example_pendulums VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(TexploreSDK 0.1 REQUIRED)

texplore_add_plugin(acrobot SOURCES acrobot.cpp ID_PREFIX com.example.pendulums)
texplore_add_plugin(pendulum_swingup SOURCES pendulum_swingup.cpp ID_PREFIX com.example.pendulums)
foreach(plugin acrobot pendulum_swingup)
  target_compile_options(${plugin} PRIVATE -Wall -Wextra)
endforeach()

# The package: build/texplore-packages/example_pendulums, installed to
# <prefix>/lib/texplore/packages/example_pendulums.
texplore_add_package(example_pendulums
  VERSION ${PROJECT_VERSION}
  DESCRIPTION "Acrobot and pendulum swing-up, with TEXPLORE experiments (the SDK's package template)"
  PLUGINS acrobot pendulum_swingup
  EXPERIMENTS experiments/acrobot_texplore.yaml experiments/pendulum_texplore.yaml
  DOCS docs/README.md)

enable_testing()
# The installed host's conformance checks on both environments.
foreach(plugin acrobot pendulum_swingup)
  add_test(NAME ${plugin}.conform COMMAND ${TEXPLORE_EXECUTABLE} conform $<TARGET_FILE:${plugin}>)
  # The library itself, not an installed copy of the package on the path.
  set_tests_properties(${plugin}.conform PROPERTIES ENVIRONMENT "TEXPLORE_PLUGIN_PATH=")
endforeach()
