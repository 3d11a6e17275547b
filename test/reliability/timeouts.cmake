# Run by ctest after gtest_discover_tests' script, which lists the tests of
# test_reliability in test_reliability_TESTS: each gets a timeout far above
# its run time (seconds; under 15 s with ASan on a loaded machine), so a hang fails it.
foreach(name IN LISTS test_reliability_TESTS)
  set_tests_properties(${name} PROPERTIES TIMEOUT 120)
endforeach()
