// KWIK linear regression (Strehl and Littman 2007; in the form of Walsh,
// Szita, Diuk and Littman 2009): regularised least squares that answers
// "I don't know" for an input its data does not yet cover. With the data's
// inputs X (m x d) and outputs y, A = I + X^T X; for a query x,
//     u = A^-1 x,   q = X u,
// and the answer is mean(y) + x^T A^-1 X^T (y - mean(y)) when ||q|| <= accuracy and ||u|| <=
// coverage, and unknown otherwise. Only X^T X and X^T y are kept, so an
// update costs O(d^2) per example and a query O(d^2), whatever m is:
// ||q||^2 = u^T X^T X u.
#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class KwikLr final : public tx::Learner {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "kwik_lr";
    i.version = "1.0.0";
    i.description =
        "KWIK linear regression (Strehl and Littman 2007, as stated by Walsh et al. 2009): "
        "regularised least squares over the inputs, each scaled to [0, 1] by the range the host "
        "gives for it, an integer input with at most one_hot_max values one-hot encoded instead "
        "(so the action of texplore_model's inputs gets an offset per action), and a constant 1. "
        "With A = I + X^T X over the training inputs X, a query x gets u = A^-1 x and q = X u; "
        "the prediction is mean(y) + x^T A^-1 X^T (y - mean(y)) (the outputs centred, so that the ridge "
        "does not shrink their mean [CHOICE]), a single outcome, when ||q||_2 <= accuracy and "
        "||u||_2 <= coverage, and no prediction (unknown) otherwise. texplore_model reports "
        "such a state-action unknown: with its unknown: optimistic it becomes R-MAX's optimistic "
        "outcome, so a planner seeks it out instead of treating it as worth 0. Departures: every "
        "example given is learned (the KWIK protocol adds only those it answered unknown on; here "
        "the host gives all of them); the norms are Euclidean [CHOICE]. For one input direction "
        "seen n times, ||u|| is about 1/(1 + n) and ||q|| about 1/sqrt(n): the defaults make it "
        "known after about 25 examples [CHOICE]. Kept: X^T X and X^T y only, so the cost of an "
        "update or a query does not grow with the data.";
    i.params = {
        tx::param::real("accuracy", "0.2",
                        "alpha_1: the largest ||q||_2 = ||X A^-1 x||_2 at which the learner "
                        "answers (how much any training example may weigh in the answer). Unitless.")
            .at_least(1e-12),
        tx::param::real("coverage", "0.1",
                        "alpha_2: the largest ||u||_2 = ||A^-1 x||_2 at which the learner answers "
                        "(how far x lies outside the span of the data). Unitless.")
            .at_least(1e-12),
        tx::param::uint32("one_hot_max", "8",
                           "An integer input with at most this many values is one-hot encoded (one "
                           "column per value); 0 = none. Count of values.")
            .range(0, 1024),
    };
    return i;
  }

  explicit KwikLr(const tx::Context& ctx) : inputs_(ctx.inputs()) {
    const tx::Params& p = ctx.params();
    accuracy_ = p.get_real("accuracy");
    coverage_ = p.get_real("coverage");
    const uint32_t one_hot_max = p.get<uint32_t>("one_hot_max");
    for (const tx::Feature& f : inputs_) {
      Column c;
      c.offset = width_;
      const double levels = std::floor(f.max) - std::ceil(f.min) + 1;
      if (f.is_integer && levels >= 1 && levels <= one_hot_max) {
        c.one_hot = true;
        c.min = std::ceil(f.min);
        c.levels = static_cast<uint32_t>(levels);
        width_ += c.levels;
      } else {
        c.min = f.min;
        c.span = f.max > f.min ? f.max - f.min : 1.0;
        width_ += 1;
      }
      columns_.push_back(c);
    }
    width_ += 1;  // the constant
    gram_ = Eigen::MatrixXd::Zero(width_, width_);
    xty_ = Eigen::VectorXd::Zero(width_);
    sum_x_ = Eigen::VectorXd::Zero(width_);
    refactor();
  }

  std::unique_ptr<tx::Learner> clone() const override { return std::make_unique<KwikLr>(*this); }

  void update(const double* inputs, const double* outputs, uint32_t count) override {
    const size_t d = inputs_.size();
    tx::check_finite_examples(inputs, outputs, count, static_cast<uint32_t>(d));
    Eigen::VectorXd x(width_);
    for (uint32_t e = 0; e < count; ++e) {
      encode(inputs + e * d, x);
      gram_.selfadjointView<Eigen::Lower>().rankUpdate(x);
      xty_ += outputs[e] * x;
      sum_x_ += x;
      sum_y_ += outputs[e];
      ++count_;
    }
    if (count > 0) refactor();
  }

  void predict(const double* input, std::vector<tx_outcome>& out) const override {
    out.clear();
    thread_local Eigen::VectorXd x, u;
    x.resize(width_);
    encode(input, x);
    u = solver_.solve(x);
    if (u.norm() > coverage_) return;
    const double q2 = u.dot(gram_.selfadjointView<Eigen::Lower>() * u);
    if (q2 > accuracy_ * accuracy_) return;
    out.push_back({mean_y_ + x.dot(theta_), 1.0});
  }

 private:
  struct Column {
    uint32_t offset = 0, levels = 0;
    bool one_hot = false;
    double min = 0, span = 1;
  };

  void encode(const double* in, Eigen::VectorXd& x) const {
    x.setZero();
    for (size_t j = 0; j < columns_.size(); ++j) {
      const Column& c = columns_[j];
      if (c.one_hot) {
        const double level = std::round(in[j]) - c.min;
        if (level >= 0 && level < c.levels) x[c.offset + static_cast<uint32_t>(level)] = 1.0;
      } else {
        x[c.offset] = (in[j] - c.min) / c.span;
      }
    }
    x[width_ - 1] = 1.0;
  }

  // A = I + X^T X, and theta = A^-1 X^T (y - mean y), after each update:
  // the outputs' mean is not shrunk towards 0 by the ridge.
  void refactor() {
    Eigen::MatrixXd a = gram_.selfadjointView<Eigen::Lower>();
    a.diagonal().array() += 1.0;
    solver_.compute(a);
    mean_y_ = count_ > 0 ? sum_y_ / static_cast<double>(count_) : 0.0;
    theta_ = solver_.solve(xty_ - mean_y_ * sum_x_);
  }

  std::vector<tx::Feature> inputs_;
  std::vector<Column> columns_;
  uint32_t width_ = 0;
  double accuracy_ = 0.2, coverage_ = 0.1;
  Eigen::MatrixXd gram_;  // X^T X (lower triangle)
  Eigen::VectorXd xty_, sum_x_, theta_;  // X^T y, X^T 1, the weights
  double sum_y_ = 0, mean_y_ = 0;
  uint64_t count_ = 0;
  Eigen::LLT<Eigen::MatrixXd> solver_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(KwikLr)
