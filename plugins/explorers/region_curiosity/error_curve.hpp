// One region's error curve: the model's errors on the real experiences in
// the region, newest last, as far back as two windows. The curve starts
// with two windows of error 1, the error of a model that has learned
// nothing there [CHOICE: the book does not say how a region with few
// samples is scored], so a region's first samples count against that.
#pragma once

#include <cstdint>
#include <deque>

namespace region_curiosity {

class ErrorCurve {
 public:
  explicit ErrorCurve(uint32_t window) : window_(window), errors_(2 * window, 1.0) {}

  void add(double error) {
    errors_.push_back(error);
    errors_.pop_front();
    ++samples_;
  }

  // Mean error over the newest window.
  double recent() const { return mean(window_, 2 * window_); }
  // R-IAC's competence progress: how much the mean error moved between the
  // window before and the newest, |e_old - e_new| (R-IAC takes the
  // absolute value so that a rise in error attracts as well).
  double progress() const {
    const double change = mean(0, window_) - mean(window_, 2 * window_);
    return change < 0 ? -change : change;
  }
  uint64_t samples() const { return samples_; }

 private:
  double mean(uint32_t from, uint32_t to) const {
    double sum = 0;
    for (uint32_t i = from; i < to; ++i) sum += errors_[i];
    return sum / static_cast<double>(to - from);
  }

  uint32_t window_;
  std::deque<double> errors_;
  uint64_t samples_ = 0;
};

}  // namespace region_curiosity
