// Welch's unequal-variance t-test, the test a results table needs to say
// "significantly better (p < 0.05)" the way the book does: two methods'
// per-trial results, each trial one sample, variances not assumed equal.
#pragma once

#include <limits>
#include <vector>

namespace texplore {

struct WelchTest {
  double t = 0;     // (mean(a) - mean(b)) / sqrt(var(a)/n_a + var(b)/n_b)
  double dof = 0;   // Welch-Satterthwaite degrees of freedom
  double p = std::numeric_limits<double>::quiet_NaN();  // two-sided; NaN when undefined
};

// NaN p (and t = dof = 0) when either sample has fewer than two values or
// both have zero variance: the test says nothing then.
WelchTest welch_test(const std::vector<double>& a, const std::vector<double>& b);

// P(|T| >= |t|) for Student's t with `dof` > 0 degrees of freedom.
double student_t_two_sided_p(double t, double dof);

// The regularized incomplete beta function I_x(a, b), 0 <= x <= 1, a, b > 0.
double regularized_incomplete_beta(double x, double a, double b);

}  // namespace texplore
