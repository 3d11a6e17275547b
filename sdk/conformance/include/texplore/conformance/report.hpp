// How a conformance check says what it found, without any test framework.
//
// A check is a function `void check(Report&, const Subject&)`. It reports a
// broken expectation with TEXPLORE_EXPECT (and keeps going), ends itself
// after one it cannot continue from with TEXPLORE_REQUIRE (as GoogleTest's
// ASSERT does), says that it does not apply with TEXPLORE_SKIP and passes on
// remarks that are no failures with TEXPLORE_NOTE:
//
//   TEXPLORE_REQUIRE(report, spec != nullptr) << "spec() returned NULL";
//   TEXPLORE_EXPECT_CMP(report, s.discount, <=, 1.0) << "discount must be in (0, 1]";
//
// The messages are built only when the expectation fails. Ending a check is
// an exception (CheckStopped) that run_check() catches; a Report only
// records.
#pragma once

#include <cmath>
#include <exception>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace texplore {
namespace conformance {

// Where a check's findings go: a RecordingReport (run_check) or the
// GoogleTest adapter (conformance/gtest.hpp).
class Report {
 public:
  virtual ~Report() = default;
  // One broken expectation, at the check's file and line.
  virtual void fail(const char* file, int line, const std::string& message) = 0;
  // The check does not apply (e.g. an optional capability is not offered).
  virtual void skip(const std::string& reason) = 0;
  // Worth telling, but no failure (e.g. an ABI 1.0 plugin has no stable id).
  virtual void note(const std::string& message) = 0;
};

// Thrown to end a check early (TEXPLORE_REQUIRE, TEXPLORE_SKIP); not an
// std::exception, so a check's own catch (const std::exception&) lets it pass.
struct CheckStopped {};

namespace detail {

// Collects a message with <<, hands it to the report when the statement ends.
class Finding {
 public:
  enum Kind { failure, fatal_failure, skip, note };
  Finding(Report& report, Kind kind, const char* file, int line)
      : report_(report), kind_(kind), file_(file), line_(line), in_flight_(std::uncaught_exceptions()) {}
  Finding(const Finding&) = delete;
  Finding& operator=(const Finding&) = delete;
  template <class T>
  Finding& operator<<(const T& value) {
    os_ << value;
    return *this;
  }
  // Throwing from here is deliberate: it ends the check like an ASSERT, and
  // it never happens while another exception unwinds the stack.
  ~Finding() noexcept(false) {
    switch (kind_) {
      case failure: report_.fail(file_, line_, os_.str()); return;
      case note: report_.note(os_.str()); return;
      case fatal_failure: report_.fail(file_, line_, os_.str()); break;
      case skip: report_.skip(os_.str()); break;
    }
    if (std::uncaught_exceptions() == in_flight_) throw CheckStopped{};
  }

 private:
  Report& report_;
  Kind kind_;
  const char* file_;
  int line_;
  int in_flight_;
  std::ostringstream os_;
};

template <class T, class = void>
struct Printable : std::false_type {};
template <class T>
struct Printable<T, std::void_t<decltype(std::declval<std::ostream&>() << std::declval<const T&>())>>
    : std::true_type {};

template <class T>
std::string show(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (Printable<T>::value) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
  } else {
    return "(a value that cannot be printed)";
  }
}

// The outcome of comparing two values; `text` (only on failure) shows both.
struct Comparison {
  bool ok = true;
  std::string text;
};

template <class A, class B, class Op>
Comparison compare(const A& a, const B& b, Op op, const char* a_text, const char* op_text,
                   const char* b_text) {
  Comparison c;
  c.ok = op(a, b);
  if (!c.ok)
    c.text = std::string("expected ") + a_text + " " + op_text + " " + b_text + ", got " + show(a) + " vs " +
             show(b) + ": ";
  return c;
}

inline Comparison near(double a, double b, double tolerance, const char* a_text, const char* b_text) {
  Comparison c;
  c.ok = std::fabs(a - b) <= tolerance;
  if (!c.ok)
    c.text = std::string("expected ") + a_text + " within " + show(tolerance) + " of " + b_text + ", got " +
             show(a) + " vs " + show(b) + ": ";
  return c;
}

}  // namespace detail
}  // namespace conformance
}  // namespace texplore

// Keeps `if (x) TEXPLORE_EXPECT(...) << ...; else ...` meaning what it says.
#define TEXPLORE_CONFORMANCE_BLOCKER_ \
  switch (0)                          \
  case 0:                             \
  default:

#define TEXPLORE_CONFORMANCE_FINDING_(report, kind) \
  ::texplore::conformance::detail::Finding(report, ::texplore::conformance::detail::Finding::kind, __FILE__, __LINE__)

// A failure unless `cond`; the check goes on.
#define TEXPLORE_EXPECT(report, cond) \
  TEXPLORE_CONFORMANCE_BLOCKER_       \
  if (cond) {                         \
  } else                              \
    TEXPLORE_CONFORMANCE_FINDING_(report, failure)

// A failure unless `cond`; the check ends.
#define TEXPLORE_REQUIRE(report, cond) \
  TEXPLORE_CONFORMANCE_BLOCKER_        \
  if (cond) {                          \
  } else                               \
    TEXPLORE_CONFORMANCE_FINDING_(report, fatal_failure)

// `a op b` (e.g. TEXPLORE_EXPECT_CMP(r, x, <=, y)); the message shows both values.
#define TEXPLORE_CONFORMANCE_CMP_(report, kind, a, op, b)                                                 \
  TEXPLORE_CONFORMANCE_BLOCKER_                                                                           \
  if (const ::texplore::conformance::detail::Comparison texplore_cmp_ = ::texplore::conformance::detail::compare( \
          (a), (b), [](const auto& x_, const auto& y_) { return x_ op y_; }, #a, #op, #b);                \
      texplore_cmp_.ok) {                                                                                 \
  } else                                                                                                  \
    TEXPLORE_CONFORMANCE_FINDING_(report, kind) << texplore_cmp_.text
#define TEXPLORE_EXPECT_CMP(report, a, op, b) TEXPLORE_CONFORMANCE_CMP_(report, failure, a, op, b)
#define TEXPLORE_REQUIRE_CMP(report, a, op, b) TEXPLORE_CONFORMANCE_CMP_(report, fatal_failure, a, op, b)

#define TEXPLORE_EXPECT_NEAR(report, a, b, tolerance)                                                    \
  TEXPLORE_CONFORMANCE_BLOCKER_                                                                          \
  if (const ::texplore::conformance::detail::Comparison texplore_cmp_ =                                  \
          ::texplore::conformance::detail::near((a), (b), (tolerance), #a, #b);                          \
      texplore_cmp_.ok) {                                                                                \
  } else                                                                                                 \
    TEXPLORE_CONFORMANCE_FINDING_(report, failure) << texplore_cmp_.text

// An unconditional failure; the check goes on.
#define TEXPLORE_FAIL(report) TEXPLORE_CONFORMANCE_FINDING_(report, failure)
// The check does not apply; it ends here (GoogleTest shows it as skipped).
#define TEXPLORE_SKIP(report) TEXPLORE_CONFORMANCE_FINDING_(report, skip)
// A remark that is no failure.
#define TEXPLORE_NOTE(report) TEXPLORE_CONFORMANCE_FINDING_(report, note)
