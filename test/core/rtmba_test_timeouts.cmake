# Run by ctest after gtest_discover_tests' script (see CMakeLists.txt), which
# lists the tests it added in test_core_TESTS; a test not in that list (the
# executable was not built) is left alone rather than made an error.
cmake_policy(PUSH)
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST); ctest scripts start with old policies
foreach(name Rtmba.RealTimeTrialStartsAndStopsThousandsOfTimes Rtmba.RealTimeEpisodeEndNeverOverlapsPlanning
             RtmbaPlanningGate.ExclusiveCallWaitsForSlicesInFlightAndHoldsNewOnesBack)
  if(name IN_LIST test_core_TESTS)
    set_tests_properties(${name} PROPERTIES TIMEOUT 120)
  endif()
endforeach()
cmake_policy(POP)
