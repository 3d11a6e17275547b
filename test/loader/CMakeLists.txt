# Plugin-loading integration tests: the loader's refusals, on the deliberately
# broken libraries of test/fixtures.
texplore_add_test(test_loader SOURCES test_loader.cpp DEPENDS texplore_test_fixtures
  LIBRARIES ${CMAKE_DL_LIBS})
target_compile_definitions(test_loader PRIVATE
  TX_FIXTURE_BROKEN_DIR="${TEXPLORE_FIXTURE_BROKEN_DIR}"
  TX_FIXTURE_REFERENCE_DIR="${TEXPLORE_FIXTURE_REFERENCE_DIR}")
