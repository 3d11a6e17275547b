// Boltzmann (soft-max) action choice, the book's comparison in Secs. 5.1.1,
// 5.1.2 and 6.2.2 (temperature tau = 0.2): P(a) = exp(Q(s,a)/tau) / sum_b
// exp(Q(s,b)/tau).
#include <cmath>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class Boltzmann final : public tx::Explorer {
 public:
  explicit Boltzmann(const tx::Context& ctx) : tau_(ctx.params().get_real("tau")) {}
  static tx::Info info() {
    return {"boltzmann", "1.0.0",
            "Soft-max action choice: action a with probability exp(Q(s,a)/tau) / sum_b exp(Q(s,b)/tau), "
            "drawn with one uniform number per choice. The exponents are taken relative to max_b Q(s,b), "
            "so large values neither overflow nor lose the choice; equal values are equally likely. "
            "Adds no planning bonus. The book's comparisons (Secs. 5.1.1, 5.1.2, 6.2.2) use tau = 0.2.",
            {tx::param::real("tau", "0.2",
                             "Temperature tau, in the units of the action values (> 0): small values "
                             "approach greedy choice, large ones uniform choice. Book: 0.2.")
                 .range(1e-9, 1e12)}};
  }
  uint32_t choose(const double*, const double* values, uint32_t n, tx::Rng& rng) const override {
    thread_local std::vector<double> weight;
    weight.resize(n);
    double best = values[0];
    for (uint32_t a = 1; a < n; ++a) best = std::max(best, values[a]);
    double total = 0;
    for (uint32_t a = 0; a < n; ++a) total += weight[a] = std::exp((values[a] - best) / tau_);
    double u = rng.uniform() * total;
    for (uint32_t a = 0; a < n; ++a) {
      if (u < weight[a]) return a;
      u -= weight[a];
    }
    // Rounding left u at or above the last weight: the last action with weight.
    for (uint32_t a = n; a-- > 0;)
      if (weight[a] > 0) return a;
    return n - 1;
  }

 private:
  double tau_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Boltzmann)
