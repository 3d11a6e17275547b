// Running one conformance check without a test framework: run_check()
// records what the check reported in a CheckResult.
#pragma once

#include <cstddef>
#include <exception>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"
#include "texplore/conformance/report.hpp"

namespace texplore {
namespace conformance {

// One check of a suite: its name (the GoogleTest TEST name too) and what it runs.
struct Check {
  const char* name;
  void (*run)(Report&, const Subject&);
};

struct Failure {
  std::string file;  // "" when the check was stopped by an error it did not expect
  int line = 0;
  std::string message;
};

struct CheckResult {
  enum class Status { passed, failed, skipped };
  std::string name;
  Status status = Status::passed;
  std::vector<Failure> failures;  // the first kMaxKept
  size_t failure_count = 0;       // all of them
  std::string skip_reason;
  std::vector<std::string> notes;

  static constexpr size_t kMaxKept = 20;
  bool passed() const { return status == Status::passed; }
  bool failed() const { return status == Status::failed; }
  bool skipped() const { return status == Status::skipped; }
};

// Keeps what a check reports.
class RecordingReport : public Report {
 public:
  explicit RecordingReport(CheckResult& result) : result_(result) {}
  void fail(const char* file, int line, const std::string& message) override {
    if (result_.failures.size() < CheckResult::kMaxKept) result_.failures.push_back({file ? file : "", line, message});
    ++result_.failure_count;
  }
  void skip(const std::string& reason) override {
    result_.status = CheckResult::Status::skipped;
    result_.skip_reason = reason;
  }
  void note(const std::string& message) override { result_.notes.push_back(message); }

 private:
  CheckResult& result_;
};

// Runs `check` on `subject`. An exception the check did not expect (e.g. a
// tx::Error from a plugin call that should have succeeded) ends it as a failure.
inline CheckResult run_check(const Check& check, const Subject& subject) {
  CheckResult result;
  result.name = check.name;
  RecordingReport report(result);
  try {
    check.run(report, subject);
  } catch (const CheckStopped&) {
  } catch (const std::exception& e) {
    report.fail(nullptr, 0, std::string("stopped by an unexpected error: ") + e.what());
  } catch (...) {
    report.fail(nullptr, 0, "stopped by an unexpected exception that is no std::exception");
  }
  if (result.failure_count > 0) result.status = CheckResult::Status::failed;
  return result;
}

}  // namespace conformance
}  // namespace texplore
