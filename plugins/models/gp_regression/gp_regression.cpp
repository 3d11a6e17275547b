// Gaussian-process regression (Rasmussen and Williams 2006, Alg. 2.1; the
// model of PILCO, Deisenroth and Rasmussen 2011, which the book compares in
// Section 5.2.1): a squared-exponential kernel over the inputs scaled to
// [0, 1], the predictive mean and variance, and a budget on the stored
// points so that the cost of a query stays bounded.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class GpRegression final : public tx::Learner {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "gp_regression";
    i.version = "1.0.0";
    i.description =
        "Gaussian-process regression (Rasmussen and Williams 2006, Alg. 2.1), the model of "
        "PILCO (Deisenroth and Rasmussen 2011) that the book's Section 5.2.1 compares: kernel "
        "k(x, x') = signal_variance * exp(-sum_j (x_j - x'_j)^2 / (2 l_j^2)) over the inputs "
        "scaled to [0, 1] by the ranges the host gives, the outputs centred on their mean, "
        "Gaussian noise of noise_variance. The prediction for x is the predictive mean m and "
        "variance v = k(x, x) - k_x^T (K + noise I)^-1 k_x + noise, given as three outcomes "
        "m - sqrt(3v), m, m + sqrt(3v) with probabilities 1/6, 2/3, 1/6 (the same mean and "
        "variance; the most likely value is m), or as m alone with predictive: mean. "
        "budget bounds the points kept (a query costs O(budget * inputs), an update "
        "O(budget^3)): keep: recent keeps the latest, keep: reservoir a uniform random subset "
        "of every example seen (reservoir sampling, drawn from the learner's seed). fit: true "
        "sets the length scales, signal and noise variance by maximising the log marginal "
        "likelihood of the kept points (gradient ascent on their logarithms, fit_iterations "
        "steps) whenever the examples seen have doubled since the last fit; the given values are the starting point, and "
        "the fit finds a local maximum (from a length scale far longer than the function's "
        "wiggles it may settle on explaining them as noise). "
        "An untrained GP has no prediction.";
    i.params = {
        tx::param::real_list("length_scales", "[0.2]",
                             "l_j per input, in units of the input's range: one value for every "
                             "input or one per input. > 0.")
            .at_least(1e-6),
        tx::param::real("signal_variance", "1", "Kernel amplitude sf^2, in squared output units.")
            .at_least(1e-12),
        tx::param::real("noise_variance", "0.01", "Observation noise sn^2, in squared output units.")
            .at_least(1e-12),
        tx::param::uint32("budget", "400", "Most training points kept. Count.").range(1, 20000),
        tx::param::string("keep", "recent",
                          "Which points the budget keeps: recent (the latest) or reservoir (a "
                          "uniform random subset of all seen).")
            .one_of("recent|reservoir"),
        tx::param::boolean("fit", "false",
                           "Fit the hyperparameters by maximising the marginal likelihood."),
        tx::param::uint32("fit_iterations", "50", "Gradient steps per fit. Count.").range(1, 10000),
        tx::param::string("predictive", "three_point",
                          "three_point: the predictive Gaussian as three outcomes with its mean and "
                          "variance; mean: the predictive mean alone.")
            .one_of("three_point|mean"),
    };
    return i;
  }

  explicit GpRegression(const tx::Context& ctx) : inputs_(ctx.inputs()), rng_(ctx.seed()) {
    const tx::Params& p = ctx.params();
    const std::vector<double> l = p.get_real_list("length_scales");
    const size_t d = inputs_.size();
    if (l.size() != 1 && l.size() != d)
      p.fail("length_scales", "needs 1 or " + std::to_string(d) + " entries, got " + std::to_string(l.size()));
    log_l_.resize(d);
    for (size_t j = 0; j < d; ++j) log_l_[j] = std::log(l.size() == 1 ? l[0] : l[j]);
    log_sf2_ = std::log(p.get_real("signal_variance"));
    log_sn2_ = std::log(p.get_real("noise_variance"));
    budget_ = p.get<uint32_t>("budget");
    reservoir_ = p.get_string("keep") == "reservoir";
    fit_ = p.get_bool("fit");
    fit_iterations_ = p.get<uint32_t>("fit_iterations");
    three_point_ = p.get_string("predictive") == "three_point";
    for (const tx::Feature& f : inputs_) {
      lo_.push_back(f.min);
      span_.push_back(f.max > f.min ? f.max - f.min : 1.0);
    }
  }

  std::unique_ptr<tx::Learner> clone() const override { return std::make_unique<GpRegression>(*this); }

  void update(const double* inputs, const double* outputs, uint32_t count) override {
    const size_t d = inputs_.size();
    tx::check_finite_examples(inputs, outputs, count, static_cast<uint32_t>(d));
    for (uint32_t e = 0; e < count; ++e) {
      std::vector<double> x(d);
      for (size_t j = 0; j < d; ++j) x[j] = (inputs[e * d + j] - lo_[j]) / span_[j];
      keep(std::move(x), outputs[e]);
    }
    if (count == 0) return;
    // Refit whenever the examples seen have doubled: with a full budget the
    // kept points keep changing, and hyperparameters fitted to an early few
    // can make the kernel matrix of later ones ill-conditioned.
    if (fit_ && x_.size() >= 2 && seen_ >= 2 * fitted_at_) {
      fit();
      fitted_at_ = seen_;
    }
    refactor();
  }

  void predict(const double* input, std::vector<tx_outcome>& out) const override {
    out.clear();
    if (x_.empty()) return;
    const size_t d = inputs_.size(), n = x_.size();
    thread_local std::vector<double> z;
    thread_local Eigen::VectorXd k, v;
    z.resize(d);
    for (size_t j = 0; j < d; ++j) z[j] = (input[j] - lo_[j]) / span_[j];
    k.resize(static_cast<Eigen::Index>(n));
    for (size_t i = 0; i < n; ++i) k[static_cast<Eigen::Index>(i)] = kernel(z.data(), x_[i].data());
    const double mean = mean_y_ + k.dot(alpha_);
    if (!three_point_) {
      out.push_back({mean, 1.0});
      return;
    }
    v = chol_.matrixL().solve(k);
    const double var = std::max(0.0, std::exp(log_sf2_) - v.squaredNorm()) + std::exp(log_sn2_);
    const double h = std::sqrt(3.0 * var);
    out.push_back({mean - h, 1.0 / 6.0});
    out.push_back({mean, 2.0 / 3.0});
    out.push_back({mean + h, 1.0 / 6.0});
  }

 private:
  double kernel(const double* a, const double* b) const {
    double s = 0;
    for (size_t j = 0; j < log_l_.size(); ++j) {
      const double t = (a[j] - b[j]) * inv_l_[j];
      s += t * t;
    }
    return std::exp(log_sf2_ - 0.5 * s);
  }

  void keep(std::vector<double> x, double y) {
    ++seen_;
    if (x_.size() < budget_) {
      x_.push_back(std::move(x));
      y_.push_back(y);
      return;
    }
    size_t slot;
    if (reservoir_) {  // Algorithm R: the new point stays with probability budget / seen
      const uint64_t r = static_cast<uint64_t>(rng_.uniform_int(0, static_cast<int64_t>(seen_) - 1));
      if (r >= budget_) return;
      slot = static_cast<size_t>(r);
    } else {
      slot = oldest_;
      oldest_ = (oldest_ + 1) % budget_;
    }
    x_[slot] = std::move(x);
    y_[slot] = y;
  }

  // K + sn^2 I = L L^T, alpha = (K + sn^2 I)^-1 (y - mean y).
  void refactor() {
    inv_l_.resize(log_l_.size());
    for (size_t j = 0; j < log_l_.size(); ++j) inv_l_[j] = std::exp(-log_l_[j]);
    const auto n = static_cast<Eigen::Index>(x_.size());
    double sum = 0;
    for (double y : y_) sum += y;
    mean_y_ = sum / static_cast<double>(n);
    Eigen::MatrixXd K(n, n);
    for (Eigen::Index a = 0; a < n; ++a)
      for (Eigen::Index b = 0; b <= a; ++b) K(a, b) = K(b, a) = kernel(x_[a].data(), x_[b].data());
    K.diagonal().array() += std::exp(log_sn2_);
    chol_.compute(K);
    if (chol_.info() != Eigen::Success) {  // numerically singular: add jitter until it factors
      for (double jitter = 1e-10; chol_.info() != Eigen::Success && jitter < 1; jitter *= 10) {
        K.diagonal().array() += jitter;
        chol_.compute(K);
      }
    }
    Eigen::VectorXd yc(n);
    for (Eigen::Index a = 0; a < n; ++a) yc[a] = y_[static_cast<size_t>(a)] - mean_y_;
    alpha_ = chol_.solve(yc);
  }

  // Rasmussen and Williams Eq. 5.9: d log p(y|X) / d theta =
  // 1/2 tr((alpha alpha^T - K^-1) dK/dtheta), on theta = log l_j, log sf^2,
  // log sn^2; plain gradient ascent with a step that halves on a worse value.
  void fit() {
    double step = 0.05;
    double best = log_likelihood();
    for (uint32_t it = 0; it < fit_iterations_; ++it) {
      const std::vector<double> g = gradient();
      const std::vector<double> before = theta();
      std::vector<double> next = before;
      double norm = 0;
      for (double x : g) norm += x * x;
      norm = std::sqrt(norm);
      if (!(norm > 1e-12)) break;
      for (size_t t = 0; t < next.size(); ++t) next[t] += step * g[t] / norm;
      set_theta(next);
      const double value = log_likelihood();
      if (std::isfinite(value) && value > best) {
        best = value;
        step *= 1.2;
      } else {
        set_theta(before);
        step *= 0.5;
        if (step < 1e-4) break;
      }
    }
    refactor();
  }

  std::vector<double> theta() const {
    std::vector<double> t = log_l_;
    t.push_back(log_sf2_);
    t.push_back(log_sn2_);
    return t;
  }
  void set_theta(const std::vector<double>& t) {
    const size_t d = log_l_.size();
    // Bounded so that a runaway step cannot make the kernel degenerate.
    for (size_t j = 0; j < d; ++j) log_l_[j] = std::clamp(t[j], std::log(1e-3), std::log(1e3));
    log_sf2_ = std::clamp(t[d], -20.0, 20.0);
    log_sn2_ = std::clamp(t[d + 1], -20.0, 10.0);
  }

  double log_likelihood() {
    refactor();
    if (chol_.info() != Eigen::Success) return -HUGE_VAL;
    Eigen::VectorXd yc(static_cast<Eigen::Index>(y_.size()));
    for (size_t a = 0; a < y_.size(); ++a) yc[static_cast<Eigen::Index>(a)] = y_[a] - mean_y_;
    const Eigen::MatrixXd L = chol_.matrixL();
    return -0.5 * yc.dot(alpha_) - L.diagonal().array().log().sum();
  }

  std::vector<double> gradient() {
    refactor();
    const auto n = static_cast<Eigen::Index>(x_.size());
    const size_t d = log_l_.size();
    const Eigen::MatrixXd Kinv = chol_.solve(Eigen::MatrixXd::Identity(n, n));
    const Eigen::MatrixXd W = alpha_ * alpha_.transpose() - Kinv;
    std::vector<double> g(d + 2, 0.0);
    for (Eigen::Index a = 0; a < n; ++a)
      for (Eigen::Index b = 0; b < n; ++b) {
        const double kab = kernel(x_[a].data(), x_[b].data());
        const double w = W(a, b);
        g[d] += 0.5 * w * kab;  // d k / d log sf^2 = k
        for (size_t j = 0; j < d; ++j) {
          const double t = (x_[a][j] - x_[b][j]) * inv_l_[j];
          g[j] += 0.5 * w * kab * t * t;  // d k / d log l_j = k (x_j - x'_j)^2 / l_j^2
        }
      }
    g[d + 1] = 0.5 * std::exp(log_sn2_) * W.trace();  // d (sn^2 I) / d log sn^2 = sn^2 I
    return g;
  }

  std::vector<tx::Feature> inputs_;
  std::vector<double> lo_, span_;
  std::vector<double> log_l_, inv_l_;
  double log_sf2_ = 0, log_sn2_ = 0;
  uint32_t budget_ = 400, fit_iterations_ = 50;
  bool reservoir_ = false, fit_ = false, three_point_ = true;
  tx::Rng rng_;
  uint64_t seen_ = 0;
  size_t oldest_ = 0;
  uint64_t fitted_at_ = 0;  // examples seen at the last fit
  std::vector<std::vector<double>> x_;  // kept inputs, scaled
  std::vector<double> y_;
  double mean_y_ = 0;
  Eigen::LLT<Eigen::MatrixXd> chol_;
  Eigen::VectorXd alpha_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(GpRegression)
