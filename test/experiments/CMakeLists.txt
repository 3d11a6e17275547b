# Experiments at scale: sweeps, parallel and resumed runs, faults, plots, MPI.
set(TEXPLORE_EXP_FIXTURE_DIR ${CMAKE_BINARY_DIR}/test/experiments-fixtures)
texplore_add_plugin(flaky_env SOURCES fixtures/flaky_env.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_EXP_FIXTURE_DIR})
texplore_add_plugin(nan_env SOURCES fixtures/nan_env.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_EXP_FIXTURE_DIR})
texplore_add_plugin(bad_learner SOURCES fixtures/bad_learner.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_EXP_FIXTURE_DIR})
texplore_add_plugin(misbehaving_envs SOURCES fixtures/misbehaving_envs.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_EXP_FIXTURE_DIR})

find_program(TEXPLORE_MPIRUN NAMES mpirun mpiexec)
find_program(TEXPLORE_GNUPLOT NAMES gnuplot)
texplore_add_test(test_experiments
  SOURCES test_sweep.cpp test_experiment.cpp test_faults.cpp test_safety.cpp test_plot.cpp test_summarize.cpp
          test_mpi.cpp test_isolation.cpp test_model_study.cpp
  DEPENDS texplore flaky_env nan_env bad_learner misbehaving_envs bad_action_explorer slow_model
          mountain_car_dynamics cart_pole_dynamics
  LIBRARIES yaml-cpp)  # test_experiment reads index.json
target_compile_definitions(test_experiments PRIVATE
  TEXPLORE_EXE="$<TARGET_FILE:texplore>"
  TEXPLORE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEXPLORE_EXP_FIXTURE_DIR="${TEXPLORE_EXP_FIXTURE_DIR}"
  TEXPLORE_STUDY_PLUGIN_DIR="${CMAKE_BINARY_DIR}/lib/texplore/study-plugins"
  TEXPLORE_CORE_FIXTURE_DIR="${CMAKE_BINARY_DIR}/test/core-fixtures"
  TEXPLORE_MPIRUN="$<IF:$<BOOL:${TEXPLORE_MPIRUN}>,${TEXPLORE_MPIRUN},>"
  TEXPLORE_TEST_WITH_MPI=$<BOOL:${TEXPLORE_WITH_MPI}>)
