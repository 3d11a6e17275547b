# test suites
add_subdirectory(core)
# Foundation: loader fixtures + conformance self-test, loader tests, ABI tests.
add_subdirectory(fixtures)
add_subdirectory(loader)
add_subdirectory(boundary)
add_subdirectory(abi)
add_subdirectory(conformance)
add_subdirectory(experiments)
add_subdirectory(reliability)
if(TEXPLORE_ROS_ENABLED)
  add_subdirectory(ros)
endif()

# In-tree plugins are built exactly as a third party's: their sources include
# only sdk/ headers (tests in plugin folders may use the core runtime).
add_test(NAME layout.plugins_include_only_sdk
  COMMAND bash -c "! grep -rlE '#include *[<\"]texplore/core/' plugins --include=*.cpp --include=*.hpp | grep -v -e '/test_[^/]*$' -e '/env_testing.hpp$' -e '/explorer_testing.hpp$'"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Docs, plugin descriptions and comments stand alone: nothing may point at a
# file outside the repository (test/docs_stand_alone.sh lists the patterns).
add_test(NAME layout.docs_stand_alone
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_stand_alone.sh ${PROJECT_SOURCE_DIR})
