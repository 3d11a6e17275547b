# test suites
