# test suites
add_subdirectory(core)
# Foundation: loader fixtures + conformance self-test, loader tests, ABI tests.
add_subdirectory(fixtures)
add_subdirectory(loader)
add_subdirectory(abi)
add_subdirectory(experiments)
