#include "texplore/core/welch_test.hpp"

#include <cmath>
#include <limits>

namespace texplore {
namespace {

// 1 + d_1 / (1 + d_2 / (1 + ...)), the continued fraction of I_x(a, b)
// (DLMF 8.17.22: I_x(a, b) = x^a (1 - x)^b / (a B(a, b)) / this), evaluated
// by the modified Lentz method; converges fast for x < (a + 1) / (a + b + 2).
double incomplete_beta_fraction(double x, double a, double b) {
  constexpr double tiny = 1e-300, tolerance = 1e-15;
  auto guard = [](double v) { return std::fabs(v) < tiny ? tiny : v; };
  double numerator_term = 1.0;  // C_j
  double denominator_term = 0;  // D_j
  double value = 1.0;           // f_j
  for (int j = 1; j <= 400; ++j) {
    const int m = j / 2;
    // d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)),
    // d_{2m}   =  m (b - m) x / ((a + 2m - 1)(a + 2m)).
    const double d = j % 2 == 1 ? -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))
                                : m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
    denominator_term = 1.0 / guard(1.0 + d * denominator_term);
    numerator_term = guard(1.0 + d / numerator_term);
    const double step = numerator_term * denominator_term;
    value *= step;
    if (std::fabs(step - 1.0) < tolerance) break;
  }
  return value;
}

double sample_variance(const std::vector<double>& v, double mean) {
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return ss / static_cast<double>(v.size() - 1);
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace

double regularized_incomplete_beta(double x, double a, double b) {
  if (!(x > 0)) return 0;
  if (!(x < 1)) return 1;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1) / (a + b + 2)) return std::exp(log_front) / (a * incomplete_beta_fraction(x, a, b));
  // I_x(a, b) = 1 - I_{1-x}(b, a), where the fraction converges fast.
  return 1.0 - std::exp(log_front) / (b * incomplete_beta_fraction(1 - x, b, a));
}

double student_t_two_sided_p(double t, double dof) {
  if (!(dof > 0) || std::isnan(t)) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(t)) return 0;
  // P(|T| >= |t|) = I_{dof / (dof + t^2)}(dof / 2, 1 / 2).
  return regularized_incomplete_beta(dof / (dof + t * t), dof / 2, 0.5);
}

WelchTest welch_test(const std::vector<double>& a, const std::vector<double>& b) {
  WelchTest r;
  if (a.size() < 2 || b.size() < 2) return r;
  const double ma = mean_of(a), mb = mean_of(b);
  const double va = sample_variance(a, ma) / static_cast<double>(a.size());
  const double vb = sample_variance(b, mb) / static_cast<double>(b.size());
  if (va + vb <= 0) return r;
  r.t = (ma - mb) / std::sqrt(va + vb);
  r.dof = (va + vb) * (va + vb) /
          (va * va / static_cast<double>(a.size() - 1) + vb * vb / static_cast<double>(b.size() - 1));
  r.p = student_t_two_sided_p(r.t, r.dof);
  return r;
}

}  // namespace texplore
