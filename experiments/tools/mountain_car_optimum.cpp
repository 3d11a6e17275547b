// The optimum that Mountain Car learning curves are compared against: value
// iteration on a fine grid of the true dynamics (docs/domains/mountain_car.md, the
// 2015 code's form: position moves with the old velocity, push noise
// U[-0.5, 0.5) in stochastic mode), then the greedy policy on that value
// function simulated from the env's start distribution. Undiscounted return
// (-1 per step, 0 on the goal step), as the learning curves report.
//
//   build/bin/mountain_car_optimum [grid=300] [episodes=20000] [stochastic=1]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "texplore/sdk/rng.hpp"

namespace {
constexpr double kPmin = -1.2, kPmax = 0.6, kVmin = -0.07, kVmax = 0.07;

struct State {
  double p, v;
};

State step(State s, double force) {
  double v = std::clamp(s.v + 0.001 * force - 0.0025 * std::cos(3 * s.p), kVmin, kVmax);
  double p = s.p + s.v;  // 2015 code: old velocity
  if (p < kPmin && v < 0) v = 0;
  p = std::clamp(p, kPmin, kPmax);
  return {p, v};
}

struct Grid {
  int n;
  std::vector<double> value;
  double at(State s) const {  // bilinear interpolation
    const double x = (s.p - kPmin) / (kPmax - kPmin) * (n - 1), y = (s.v - kVmin) / (kVmax - kVmin) * (n - 1);
    const int i = std::clamp(static_cast<int>(x), 0, n - 2), j = std::clamp(static_cast<int>(y), 0, n - 2);
    const double fx = x - i, fy = y - j;
    auto V = [&](int a, int b) { return value[static_cast<size_t>(a) * n + b]; };
    return (1 - fx) * ((1 - fy) * V(i, j) + fy * V(i, j + 1)) + fx * ((1 - fy) * V(i + 1, j) + fy * V(i + 1, j + 1));
  }
};

double q(const Grid& g, State s, int action, const std::vector<double>& noise) {
  double total = 0;
  for (double u : noise) {
    const State n = step(s, (action - 1) + u);
    total += n.p >= kPmax ? 0.0 : -1.0 + g.at(n);
  }
  return total / noise.size();
}
}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 300;
  const int episodes = argc > 2 ? std::atoi(argv[2]) : 20000;
  const bool stochastic = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  std::vector<double> noise = {0.0};
  if (stochastic) {
    noise.clear();
    for (int k = 0; k < 9; ++k) noise.push_back(-0.5 + (k + 0.5) / 9.0);
  }
  Grid g{n, std::vector<double>(static_cast<size_t>(n) * n, 0.0)};
  for (int sweep = 0; sweep < 5000; ++sweep) {
    double delta = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const State s{kPmin + (kPmax - kPmin) * i / (n - 1), kVmin + (kVmax - kVmin) * j / (n - 1)};
        double best = -1e18;
        if (s.p >= kPmax) best = 0;
        else
          for (int a = 0; a < 3; ++a) best = std::max(best, q(g, s, a, noise));
        double& cell = g.value[static_cast<size_t>(i) * n + j];
        delta = std::max(delta, std::fabs(best - cell));
        cell = best;
      }
    if (delta < 1e-6) break;
  }
  tx::Rng rng(12345);
  double total = 0, total_sq = 0;
  for (int e = 0; e < episodes; ++e) {
    State s{rng.uniform(-1.2, 0.59), rng.uniform(-0.07, 0.07)};
    double ret = 0;
    for (int t = 0; t < 1000; ++t) {
      int best = 0;
      double bq = -1e18;
      for (int a = 0; a < 3; ++a) {
        const double v = q(g, s, a, noise);
        if (v > bq) bq = v, best = a;
      }
      const double u = stochastic ? rng.uniform(-0.5, 0.5) : 0.0;
      s = step(s, (best - 1) + u);
      if (s.p >= kPmax) break;
      ret -= 1;
    }
    total += ret;
    total_sq += ret * ret;
  }
  const double mean = total / episodes, sd = std::sqrt(std::max(0.0, total_sq / episodes - mean * mean));
  std::printf("mountain car optimum (grid %d, %s): mean return %.2f +- %.2f (95%% CI, %d episodes)\n", n,
              stochastic ? "stochastic" : "deterministic", mean, 1.96 * sd / std::sqrt(episodes), episodes);
  return 0;
}
