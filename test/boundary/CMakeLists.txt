# The ABI boundary seen from both sides: the contracts the SDK enforces for a
# plugin author and the host services a plugin receives (sessions, host
# extensions), with fixture plugins built like any third party's.
set(TEXPLORE_BOUNDARY_FIXTURE_DIR ${CMAKE_BINARY_DIR}/test/boundary-fixtures)
set(TEXPLORE_BOUNDARY_OUTSIDE_DIR ${CMAKE_BINARY_DIR}/test/boundary-outside)
texplore_add_plugin(contract_fixtures SOURCES fixtures/contract_fixtures.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_BOUNDARY_FIXTURE_DIR})
texplore_add_plugin(fixture_bad_width_schema SOURCES fixtures/bad_width_schema.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_BOUNDARY_OUTSIDE_DIR})
texplore_add_plugin(fixture_file_learner SOURCES fixtures/file_learner.cpp FIXTURE
  OUTPUT_DIRECTORY ${TEXPLORE_BOUNDARY_OUTSIDE_DIR})

texplore_add_test(test_boundary SOURCES test_sdk_contracts.cpp test_host_services.cpp
  DEPENDS contract_fixtures fixture_bad_width_schema fixture_file_learner texplore_test_fixtures)
target_compile_definitions(test_boundary PRIVATE
  TX_BOUNDARY_FIXTURE_DIR="${TEXPLORE_BOUNDARY_FIXTURE_DIR}"
  TX_BOUNDARY_OUTSIDE_DIR="${TEXPLORE_BOUNDARY_OUTSIDE_DIR}"
  TX_FIXTURE_REFERENCE_DIR="${TEXPLORE_FIXTURE_REFERENCE_DIR}")
