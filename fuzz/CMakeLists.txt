# libFuzzer targets (see docs/reliability.md). Only with TEXPLORE_FUZZ in a
# clang build directory, where cmake/TexploreFuzz.cmake has instrumented
# everything; build them alone with `--target texplore_fuzz`, which builds
# texplore_host and texplore_run (static here) and no plugin.
add_custom_target(texplore_fuzz)

# The seed corpus: every experiment in experiments/ and the regression files
# of test/reliability (all but the bombs, whose every mutation would spend a
# whole budget), copied flat into fuzz/seeds at build time.
file(GLOB_RECURSE texplore_fuzz_seeds CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/experiments/*.yaml ${PROJECT_SOURCE_DIR}/test/reliability/yaml/*.yaml)
list(FILTER texplore_fuzz_seeds EXCLUDE REGEX "_bomb\\.yaml$")
set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set(seed_copies)
foreach(seed IN LISTS texplore_fuzz_seeds)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${seed})
  string(REPLACE "/" "_" flat ${rel})
  add_custom_command(OUTPUT ${seed_dir}/${flat}
    COMMAND ${CMAKE_COMMAND} -E copy ${seed} ${seed_dir}/${flat}
    DEPENDS ${seed} VERBATIM)
  list(APPEND seed_copies ${seed_dir}/${flat})
endforeach()
add_custom_target(texplore_fuzz_seeds DEPENDS ${seed_copies})
add_dependencies(texplore_fuzz texplore_fuzz_seeds)

# texplore_fuzz_target(NAME SOURCES... LIBRARIES...)
function(texplore_fuzz_target NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE ${ARG_LIBRARIES} texplore_warnings)
  target_link_options(${NAME} PRIVATE -fsanitize=fuzzer)
  add_dependencies(texplore_fuzz ${NAME})
endfunction()

# The sweep is compiled in directly: it is all of texplore_lab this needs.
texplore_fuzz_target(fuzz_experiment_yaml
  SOURCES fuzz_experiment_yaml.cpp ${PROJECT_SOURCE_DIR}/core/src/sweep.cpp
  LIBRARIES texplore_run)
texplore_fuzz_target(fuzz_params SOURCES fuzz_params.cpp LIBRARIES texplore_host)
