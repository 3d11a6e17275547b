// The conformance suites as GoogleTest TESTs: each check of checks.hpp runs
// in a TEST of its own name, its failures forwarded to ADD_FAILURE at the
// check's file and line, its skips to GTEST_SKIP.
//
//   TEXPLORE_ENV_CONFORMANCE(Suite, "env_name", "yaml params");
//   TEXPLORE_LEARNER_CONFORMANCE(Suite, "learner_name", "yaml params", num_inputs);
//   TEXPLORE_MODEL_CONFORMANCE(Suite, "model_name", "yaml params",
//                              "env_name", "env yaml params", history_length);
//   TEXPLORE_PLANNER_CONFORMANCE(Suite, "planner_name", "yaml params",
//                                "model_name", "model yaml params",
//                                "env_name", "env yaml params");
//   TEXPLORE_EXPLORER_CONFORMANCE(Suite, "explorer_name", "yaml params",
//                                 "env_name", "env yaml params");
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <iostream>
#include <string>

#include "texplore/conformance/checks.hpp"

namespace texplore {
namespace conformance {

// Forwards a check's findings to the running GoogleTest test.
class GTestReport : public Report {
 public:
  void fail(const char* file, int line, const std::string& message) override {
    ADD_FAILURE_AT(file, line) << message;
  }
  void skip(const std::string& reason) override {
    skipped_ = true;
    reason_ = reason;
  }
  void note(const std::string& message) override {
    ::testing::Test::RecordProperty("note", message);
    std::cout << "[   NOTE   ] " << message << std::endl;
  }
  bool skipped() const { return skipped_; }
  const std::string& skip_reason() const { return reason_; }

 private:
  bool skipped_ = false;
  std::string reason_;
};

inline void run_in_gtest(void (*check)(Report&, const Subject&), const Subject& subject) {
  GTestReport report;
  try {
    check(report, subject);
  } catch (const CheckStopped&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << "stopped by an unexpected error: " << e.what();
  }
  if (report.skipped()) GTEST_SKIP() << report.skip_reason();
}

// The helpers of the GoogleTest-only suites (texplore 0.1), for tests that
// call them directly: failures go to the running test.

// nullptr (and a failure) when `name` is not loaded; a failure when it is
// of another kind.
inline const PluginInfo* require_plugin(tx_kind kind, const std::string& name) {
  GTestReport report;
  try {
    return &require_plugin(report, kind, name);
  } catch (const CheckStopped&) {
    return runtime().find(name);
  }
}

inline void check_unknown_key_refused(tx_kind kind, const Recipe& base) {
  GTestReport report;
  try {
    check_unknown_key_refused(report, kind, base);
  } catch (const CheckStopped&) {
  }
}

inline void check_bad_values_refused(tx_kind kind, const Recipe& base) {
  GTestReport report;
  try {
    check_bad_values_refused(report, kind, base);
  } catch (const CheckStopped&) {
  }
}

inline void check_documented(tx_kind kind, const std::string& name) {
  GTestReport report;
  try {
    check_documented(report, kind, name);
  } catch (const CheckStopped&) {
  }
}

template <class Body>
void run_concurrently(Body body) {
  run_concurrently(kThreads, body);
}

template <class F>
void expect_refused(F&& f, tx_status status, const std::string& word, const std::string& what) {
  GTestReport report;
  expect_refused(report, std::forward<F>(f), status, word, what);
}

}  // namespace conformance
}  // namespace texplore

#define TEXPLORE_CONFORMANCE_GTEST_(TEST_NAME, FN, SUITE, SUBJECT) \
  TEST(SUITE, TEST_NAME) { ::texplore::conformance::run_in_gtest(&FN, SUBJECT); }

#define TEXPLORE_ENV_CONFORMANCE(SUITE, NAME, PARAMS)                                                      \
  TEXPLORE_ENV_CHECKS_(TEXPLORE_CONFORMANCE_GTEST_, SUITE, ::texplore::conformance::env_subject(NAME, PARAMS)) \
  static_assert(true, "")

#define TEXPLORE_LEARNER_CONFORMANCE(SUITE, NAME, PARAMS, NUM_INPUTS)           \
  TEXPLORE_LEARNER_CHECKS_(TEXPLORE_CONFORMANCE_GTEST_, SUITE,                  \
                           ::texplore::conformance::learner_subject(NAME, PARAMS, NUM_INPUTS)) \
  static_assert(true, "")

#define TEXPLORE_MODEL_CONFORMANCE(SUITE, NAME, PARAMS, ENV, ENV_PARAMS, K)    \
  TEXPLORE_MODEL_CHECKS_(TEXPLORE_CONFORMANCE_GTEST_, SUITE,                    \
                         ::texplore::conformance::model_subject(NAME, PARAMS, ENV, ENV_PARAMS, K)) \
  static_assert(true, "")

#define TEXPLORE_PLANNER_CONFORMANCE(SUITE, NAME, PARAMS, MODEL, MODEL_PARAMS, ENV, ENV_PARAMS)        \
  TEXPLORE_PLANNER_CHECKS_(TEXPLORE_CONFORMANCE_GTEST_, SUITE,                                          \
                           ::texplore::conformance::planner_subject(NAME, PARAMS, MODEL, MODEL_PARAMS, ENV, \
                                                                    ENV_PARAMS))                        \
  static_assert(true, "")

#define TEXPLORE_EXPLORER_CONFORMANCE(SUITE, NAME, PARAMS, ENV, ENV_PARAMS)    \
  TEXPLORE_EXPLORER_CHECKS_(TEXPLORE_CONFORMANCE_GTEST_, SUITE,                 \
                            ::texplore::conformance::explorer_subject(NAME, PARAMS, ENV, ENV_PARAMS)) \
  static_assert(true, "")
