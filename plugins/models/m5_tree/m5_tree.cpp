// Incremental M5 linear regression tree (book §4.1.1; Quinlan 1992): the
// continuous learner of Continuous TEXPLORE's random forests (Alg. A.4).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "../tree_common/incremental_tree.hpp"
#include "texplore/sdk.hpp"

namespace {

// Standard-deviation reductions below this fraction of the node's output
// range are rounding noise.
constexpr double kMinSdr = 1e-10;
// A model whose mean absolute training error is below this fraction of the
// node's output range fits exactly; counting it as 0 keeps the ridge's tiny
// bias from deciding pruning between exact fits.
constexpr double kExactFit = 1e-7;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint32_t kNoModel = std::numeric_limits<uint32_t>::max();

struct M5Extra {
  double lm_est = 0;           // pruning error of the node's linear model (see PruneError)
  double est = 0;              // pruning error of the node as pruned
  uint32_t model = kNoModel;   // its model's slot in hot_coef_ when queries reach it
  uint32_t fresh = 0;          // its model's slot among this round's refits
  uint32_t fitted_n = 0;       // examples at its last fit (0: never fitted)
  bool refit = false;          // refitted in this round
  bool stop = false;           // queries stop here: a leaf, or a subtree pruned to its model
};

// The error pruning compares: Quinlan's estimate for unseen cases, or the
// training error itself, as the book's §4.1.1 words it ("smaller prediction
// error on the training set than the sub-tree").
enum class PruneError { estimated, training };

struct M5Options {
  txtree::Settings tree;
  double ridge = 1e-9;
  bool all_inputs = false;
  bool prune = true;
  PruneError prune_error = PruneError::estimated;
};

// Work memory for the fits, not copied with the tree; the design matrix
// lives in a buffer that only grows, so refits do not allocate.
struct FitScratch {
  std::vector<double> zbuf;
  Eigen::VectorXd ybuf;
  Eigen::MatrixXd a;
  Eigen::VectorXd b, beta;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  std::vector<uint32_t> cols;
  std::vector<double> mu, sd;
  FitScratch() = default;
  FitScratch(const FitScratch&) {}
  FitScratch& operator=(const FitScratch&) { return *this; }
};

class M5Core : public txtree::TreeBase<M5Core, M5Extra> {
  using Base = txtree::TreeBase<M5Core, M5Extra>;
  friend Base;

 public:
  M5Core(uint32_t p, const M5Options& o) : Base(p, o.tree), opt_(o) {}

  bool predict_value(const double* x, double& v) const {
    if (q_.empty()) return false;
    const double* w = hot_coef_.data() + static_cast<size_t>(txtree::descend(q_.data(), x)) * (p_ + 1);
    double s = w[0];
    for (uint32_t j = 0; j < p_; ++j) s += w[j + 1] * x[j];
    v = s;
    return true;
  }

 private:
  struct Entry {
    double x, y;
  };
  struct Sums {
    double s1, s2;
  };

  void on_add(uint32_t) {}

  static double sd_of(double n, double s1, double s2) {
    return std::sqrt(std::max(0.0, (s2 - s1 * s1 / n) / n));
  }

  // Best standard-deviation-reduction split (§4.1.1, M5) over numeric and
  // categorical tests of the candidate inputs. Sums run over the examples
  // ordered by (value, example index), a canonical order; the scan keeps the
  // first candidate of the largest sdr above the floor.
  //
  // Exact shortcuts (the chosen split and its score are bit-identical to
  // scoring every candidate in order):
  //   * `beaten` proves cheaply (multiplications only) that a candidate's
  //     sdr, as sdr_of() would round it, is <= a threshold; such candidates
  //     are not scored. The threshold is the larger of (a) the best so far
  //     (or the floor), which a later candidate must exceed to replace it,
  //     and (b) `below`, a number strictly below the sdr of some candidate
  //     already scored out of order (a probe): then the first candidate of
  //     the largest sdr is never skipped, so the in-order scan of the rest
  //     still ends on it. Probes: `hint` (the node's split before this
  //     example, usually the best again) and a few evenly spaced numeric
  //     tests per input; they give a good threshold before the scan climbs
  //     to the peak.
  //   * An input whose sd_all does not exceed the threshold is skipped: no
  //     candidate's sdr exceeds sd_all.
  //   * The categorical test of the smallest value has the false branch of
  //     the numeric test at the first boundary as its true branch, with the
  //     same sums formed in the same order: the same sdr, considered later,
  //     so it never replaces the best.
  // Every scored candidate gets exactly the arithmetic it always got.
  txtree::Split find(const uint32_t* const* sorted, uint32_t n, const uint8_t* mask, const txtree::Test& hint) {
    const uint32_t* idx = sorted[0];
    double ymin = y_[idx[0]], ymax = ymin;
    for (uint32_t r = 1; r < n; ++r) {
      ymin = std::min(ymin, y_[idx[r]]);
      ymax = std::max(ymax, y_[idx[r]]);
    }
    txtree::Split best;
    if (ymin == ymax) return best;
    const double shift = 0.5 * (ymin + ymax), floor_sdr = kMinSdr * (ymax - ymin);
    const double ylo = ymin - shift, yhi = ymax - shift;  // every shifted output is in [ylo, yhi]
    const double dn = n;
    double below = -kInf;
    auto probe = [&](double v) {
      if (v == v) below = std::max(below, std::nextafter(v, -kInf));
    };
    // Input f's (value, shifted output) in list order, and prefix sums:
    // pre[r] holds the sums of e[0..r], formed as the in-order scan forms
    // them (the last ones are the totals). False if f has one value.
    auto gather = [&](uint32_t f, Entry* e, Sums* pre) {
      const uint32_t* l = sorted[f];
      if (input(l[0])[f] == input(l[n - 1])[f]) return false;  // no test
      double s1 = 0, s2 = 0;
      for (uint32_t r = 0; r < n; ++r) {
        const uint32_t k = l[r];
        const double y = y_[k] - shift;
        e[r] = {input(k)[f], y};
        s1 += y, s2 += y * y;
        pre[r] = {s1, s2};
      }
      return true;
    };
    auto& ebuf = entries_.v;
    auto& pbuf = prefix_.v;
    ebuf.resize(2 * static_cast<size_t>(n));
    pbuf.resize(2 * static_cast<size_t>(n));
    // The hinted input first, into the second halves of the buffers.
    const uint32_t hf = hint.valid() && mask[hint.feature] ? static_cast<uint32_t>(hint.feature) : p_;
    const bool hint_varies = hf < p_ && gather(hf, ebuf.data() + n, pbuf.data() + n);
    if (hint_varies) {
      const Entry* e = ebuf.data() + n;
      const Sums* pre = pbuf.data() + n;
      const double s1 = pre[n - 1].s1, s2 = pre[n - 1].s2, sd_all = sd_of(dn, s1, s2);
      const double t = hint.threshold;
      // The first example whose value is not below t (numeric: above t).
      const uint32_t r = static_cast<uint32_t>(
          hint.categorical ? std::lower_bound(e, e + n, t, [](const Entry& a, double v) { return a.x < v; }) - e
                           : std::upper_bound(e, e + n, t, [](double v, const Entry& a) { return v < a.x; }) - e);
      if (!hint.categorical && r > 0 && r < n) {  // x > e[r - 1].x
        probe(sdr_of(dn, sd_all, s1, s2, r, pre[r - 1].s1, pre[r - 1].s2));
      } else if (hint.categorical && r > 0 && r < n && e[r].x == t) {  // x = t, not the first value
        uint32_t b = r;
        double r1 = 0, r2 = 0;
        while (b < n && e[b].x == e[r].x) r1 += e[b].y, r2 += e[b].y * e[b].y, ++b;
        probe(sdr_of(dn, sd_all, s1, s2, b - r, r1, r2));
      }
    }
    for (uint32_t f = 0; f < p_; ++f) {
      if (!mask[f]) continue;
      Entry* e = ebuf.data();
      Sums* pre = pbuf.data();
      if (f == hf) {
        if (!hint_varies) continue;
        e += n;
        pre += n;
      } else if (!gather(f, e, pre)) {
        continue;
      }
      const double s1 = pre[n - 1].s1, s2 = pre[n - 1].s2;
      const double sd_all = sd_of(dn, s1, s2);
      if (n >= kProbeMin) {
        for (uint32_t j = 1; j <= kProbes; ++j) {
          const uint32_t r = static_cast<uint32_t>(static_cast<uint64_t>(n - 1) * j / (kProbes + 1));
          if (e[r].x == e[r + 1].x) continue;  // not a candidate
          probe(sdr_of(dn, sd_all, s1, s2, r + 1, pre[r].s1, pre[r].s2));
        }
      }
      double thr = std::max(below, best.valid() ? best.score : floor_sdr);
      if (!(sd_all > thr)) continue;
      double cut = beaten_cut(dn, sd_all, thr);
      const int32_t fi = static_cast<int32_t>(f);
      auto consider = [&](double na, double a1, double a2, bool cat, double t, uint32_t n_true) {
        const double sdr = sdr_of(dn, sd_all, s1, s2, na, a1, a2);
        if (sdr > floor_sdr && (!best.valid() || sdr > best.score)) {
          best = {fi, cat, t, sdr, n_true};
          if (sdr > thr) {
            thr = sdr;
            cut = beaten_cut(dn, sd_all, thr);
          }
        }
      };
      // x > v, the prefix being the false branch; the boundaries after
      // e[r0 .. r1) at once when block_beaten() rules them all out.
      const double mag = 4 * dn * s2 + 2 * s1 * s1;
      auto block = [&](uint32_t r0, uint32_t r1) {
        return r1 - r0 > 1 && block_beaten(cut, mag, r0 + 1, pre[r0].s1, pre[r0].s2, dn - r1,
                                           s1 - pre[r1 - 1].s1, s2 - pre[r1 - 1].s2);
      };
      for (uint32_t r0 = 0; r0 + 1 < n; r0 += kBlock) {
        const uint32_t r1 = std::min(r0 + kBlock, n - 1);
        if (block(r0, r1)) continue;
        for (uint32_t q0 = r0; q0 < r1; q0 += kSubBlock) {
          const uint32_t q1 = std::min(q0 + kSubBlock, r1);
          if (block(q0, q1)) continue;
          for (uint32_t r = q0; r < q1; ++r) {
            if (e[r].x == e[r + 1].x) continue;
            const double na = r + 1, a1 = pre[r].s1, a2 = pre[r].s2;
            if (beaten(cut, na, a1, a2, dn - na, s1 - a1, s2 - a2)) continue;
            consider(na, a1, a2, false, e[r].x, n - (r + 1));
          }
        }
      }
      // x = v, from the second value on (the first one's test is never
      // chosen, see above); kSingles values held by one example each at
      // once when singles_beaten() rules them all out.
      uint32_t a = 1;
      while (e[a].x == e[0].x) ++a;  // some value differs
      // Often every value held by one example is ruled out at once (their
      // outputs lie in [ylo, yhi]); only the others are then visited.
      const bool singles_out = singles_beaten(cut, dn, s1, s2, ylo, yhi);
      while (a < n) {
        if (singles_out) {
          while (a + 1 < n && e[a].x != e[a + 1].x) ++a;  // e[a] is alone
          if (a + 1 >= n) break;                          // the last one, alone
        }
        const uint32_t len = std::min(kSingles, n - a);
        uint32_t m = 0;
        double lo = e[a].y, hi = lo;
        while (m < len && (a + m + 1 == n || e[a + m].x != e[a + m + 1].x)) {
          lo = std::min(lo, e[a + m].y);
          hi = std::max(hi, e[a + m].y);
          ++m;
        }
        if (m == len && singles_beaten(cut, dn, s1, s2, lo, hi)) {
          a += len;
          continue;
        }
        for (const uint32_t stop = a + std::max(m, 1u); a < stop;) {  // one value at a time
          uint32_t b = a;
          double r1 = 0, r2 = 0;
          while (b < n && e[b].x == e[a].x) r1 += e[b].y, r2 += e[b].y * e[b].y, ++b;
          // The rest alone often rules the test out (a single example's
          // side has no deviation).
          const double na = b - a, nb = dn - na, b1 = s1 - r1, b2 = s2 - r2;
          if (!(lower_x(nb, b1, b2) >= cut) && !beaten(cut, na, r1, r2, nb, b1, b2))
            consider(na, r1, r2, true, e[a].x, b - a);
          a = b;
        }
      }
    }
    return best;
  }

  // The score of a split whose first side has na examples and sums a1, a2.
  static double sdr_of(double dn, double sd_all, double s1, double s2, double na, double a1, double a2) {
    const double nb = dn - na;
    return sd_all - (na * sd_of(na, a1, a2) + nb * sd_of(nb, s1 - a1, s2 - a2)) / dn;
  }
  static constexpr uint32_t kProbes = 7, kProbeMin = 32, kBlock = 32, kSubBlock = 8, kSingles = 16;

  // The skip test. For one side of a split with count m and sums t1, t2,
  // consider() computes m * sd_of(m, t1, t2) = sqrt(X) up to rounding, with
  // X = m^2 * max(0, (t2 - t1^2/m)/m) as rounded there. lower_x() is a lower
  // bound of X: m*t2 - t1^2 less kSlack * (|m*t2| + t1^2) and kTiny, far more
  // than the rounding that separates the two (a few relative errors of 2^-53
  // of those magnitudes, and absolute errors below 1e-320 where a result is
  // subnormal). The rounded sdr is <= thr whenever sqrt(Xa) + sqrt(Xb) >= R,
  // R = dn * (sd_all - thr) / (1 - 2^-53)^4: then sd_all - sdr's rounded
  // divisor is at least sd_all - thr. beaten_cut() bounds R^2 from above
  // (each rounding pushed up by 1 + kSlack, plus kTiny), and beaten() checks
  // sqrt(xa) + sqrt(xb) >= sqrt(cut), i.e. xa + xb + 2 sqrt(xa xb) >= cut,
  // each rounding pushed the safe way: either xa + xb reaches cut alone or
  // 4 xa xb >= (cut - xa - xb)^2. NaNs and overflows answer false (the
  // candidate is evaluated).
  static constexpr double kSlack = 1.0 / (1ull << 40);  // ~9.1e-13; 1 +- kSlack are exact
  static constexpr double kTiny = 1e-300;
  static double lower_x(double m, double t1, double t2) { return lower_pq(m * t2, t1 * t1); }
  static double lower_pq(double p, double q) {
    const double lo = ((p - q) - kSlack * (std::fabs(p) + q)) - kTiny;
    return lo > 0 ? lo : 0.0;
  }
  static double beaten_cut(double dn, double sd_all, double thr) {
    const double r = (dn * (sd_all - thr)) * (1 + kSlack);
    return (r * r) * (1 + kSlack) + kTiny;
  }
  static bool beaten(double cut, double na, double a1, double a2, double nb, double b1, double b2) {
    return beaten_x(cut, lower_x(na, a1, a2), lower_x(nb, b1, b2));
  }
  // The same for every numeric test after e[r0 .. r1), r1 - r0 <= 64, from
  // the first test's false branch (na0, a1, a2) and the last one's true
  // branch (nb1, b1, b2). In exact arithmetic a side's X only grows as it
  // gains examples, so the false branch's X is smallest at the first test
  // and the true branch's at the last. The sums are rounded, so each step
  // may break that by at most 2.3 * 2^-53 * mag, mag = 4 n s2 + 2 s1^2
  // (mag bounds n t2 + t1^2 on either side, |a1|^2 <= (1 + 3 n 2^-53) n s2
  // by Cauchy-Schwarz); with the conversions to X, a block of 64 loses less
  // than 160 * 2^-53 * mag, and kSlack * mag is 50 times that.
  static bool block_beaten(double cut, double mag, double na0, double a1, double a2, double nb1,
                           double b1, double b2) {
    const double slack = kSlack * mag + kTiny;
    const double xa = (na0 * a2 - a1 * a1) - slack, xb = (nb1 * b2 - b1 * b1) - slack;
    return beaten_x(cut, xa > 0 ? xa : 0.0, xb > 0 ? xb : 0.0);
  }
  // The same for the categorical tests of values held by one example each,
  // with outputs (shifted) in [ylo, yhi]: the test's side is that example
  // (sums y, y^2 as rounded from 0), the rest has nb = dn - 1, b1 = s1 - y
  // and b2 = s2 - y^2 >= 0 (s2 sums y^2 among non-negative terms). Its
  // lower_pq() of the extremes bounds every such test's Xb; sqrt(Xb) alone
  // reaching sqrt(cut) suffices.
  static bool singles_beaten(double cut, double dn, double s1, double s2, double ylo, double yhi) {
    const double q = std::max(ylo * ylo, yhi * yhi);
    const double bl = s1 - yhi, bh = s1 - ylo;
    return lower_pq((dn - 1) * (s2 - q), std::max(bl * bl, bh * bh)) >= cut;
  }
  static bool beaten_x(double cut, double xa, double xb) {
    const double w = cut - (xa + xb) * (1 - kSlack);
    if (w <= 0) return true;
    const double wh = w * (1 + kSlack);
    const double rhs = (wh * wh) * (1 + kSlack) + kTiny;
    return rhs < kInf && (4 * xa * xb) * (1 - kSlack) >= rhs;
  }

  // out[c] = the sum of input cols[c] over the examples ex[0, n), in that
  // order, and returns the sum of their outputs, likewise: one running sum
  // each, kept in registers for few columns.
  double column_sums(const uint32_t* ex, uint32_t n, const uint32_t* cols, size_t q, double* out) const {
    switch (q) {
      case 0: return column_sums_fixed<0>(ex, n, cols, out);
      case 1: return column_sums_fixed<1>(ex, n, cols, out);
      case 2: return column_sums_fixed<2>(ex, n, cols, out);
      case 3: return column_sums_fixed<3>(ex, n, cols, out);
      case 4: return column_sums_fixed<4>(ex, n, cols, out);
      case 5: return column_sums_fixed<5>(ex, n, cols, out);
      case 6: return column_sums_fixed<6>(ex, n, cols, out);
      case 7: return column_sums_fixed<7>(ex, n, cols, out);
      case 8: return column_sums_fixed<8>(ex, n, cols, out);
      default: {
        double sy = 0;
        for (size_t c = 0; c < q; ++c) out[c] = 0;
        for (uint32_t r = 0; r < n; ++r) {
          sy += y_[ex[r]];
          for (size_t c = 0; c < q; ++c) out[c] += input(ex[r])[cols[c]];
        }
        return sy;
      }
    }
  }
  template <size_t Q>
  double column_sums_fixed(const uint32_t* ex, uint32_t n, const uint32_t* cols, double* out) const {
    double sy = 0, acc[Q + 1] = {};
    uint32_t at[Q + 1] = {};
    for (size_t c = 0; c < Q; ++c) at[c] = cols[c];
    for (uint32_t r = 0; r < n; ++r) {
      sy += y_[ex[r]];
      const double* x = input(ex[r]);
      for (size_t c = 0; c < Q; ++c) acc[c] += x[at[c]];
    }
    for (size_t c = 0; c < Q; ++c) out[c] = acc[c];
    return sy;
  }

  // Least squares on standardised inputs with a small ridge, over the node's
  // examples in range order (canonical). M5's restriction: only inputs
  // tested somewhere in the subtree, unless all_inputs. Returns the mean
  // absolute training error (times M5's (n + v) / (n - v) with
  // prune_error: estimated); writes w0..wp at `w`.
  double fit(uint32_t i, const uint64_t* refs, double* w) {
    const uint32_t* ex = examples_of(i);
    const uint32_t n = nodes_[i].count();
    const double dn = n;
    auto& s = fit_;
    s.cols.clear();
    for (uint32_t j = 0; j < p_; ++j) {
      if (refs && !((refs[j / 64] >> (j % 64)) & 1u)) continue;
      const double v0 = input(ex[0])[j];
      bool varies = false;
      for (uint32_t r = 1; r < n && !varies; ++r) varies = input(ex[r])[j] != v0;
      if (varies) s.cols.push_back(j);
    }
    const Eigen::Index q = static_cast<Eigen::Index>(s.cols.size());
    // The output's and the inputs' sums, each in range order.
    s.mu.assign(s.cols.size(), 0.0);
    s.sd.assign(s.cols.size(), 0.0);
    double ybar = column_sums(ex, n, s.cols.data(), s.cols.size(), s.mu.data());
    ybar /= dn;
    std::fill(w, w + p_ + 1, 0.0);
    w[0] = ybar;
    if (q > 0) {
      for (auto& m : s.mu) m /= dn;
      if (s.zbuf.size() < static_cast<size_t>(n) * q) s.zbuf.resize(static_cast<size_t>(n) * q);
      if (s.ybuf.size() < n) s.ybuf.resize(n);
      Eigen::Map<Eigen::MatrixXd> z(s.zbuf.data(), n, q);
      auto y = s.ybuf.head(n);
      for (uint32_t r = 0; r < n; ++r) {
        const double* x = input(ex[r]);
        for (Eigen::Index c = 0; c < q; ++c) z(r, c) = x[s.cols[c]] - s.mu[c];
        y(r) = y_[ex[r]] - ybar;
      }
      for (Eigen::Index c = 0; c < q; ++c) {
        s.sd[c] = std::sqrt(z.col(c).squaredNorm() / dn);
        z.col(c) /= s.sd[c];
      }
      s.a.noalias() = z.transpose() * z;
      s.a /= dn;
      s.a.diagonal().array() += opt_.ridge;
      s.b.noalias() = z.transpose() * y;
      s.b /= dn;
      s.ldlt.compute(s.a);  // a reused LDLT object: the same factorisation, no allocation
      s.beta = s.ldlt.solve(s.b);
      for (Eigen::Index c = 0; c < q; ++c) {
        const double wc = s.beta(c) / s.sd[c];
        w[s.cols[c] + 1] = wc;
        w[0] -= wc * s.mu[c];
      }
    }
    // The other weights are 0: adding their products (+-0, the inputs are
    // finite) could only change the sign of a zero prediction, which
    // |y - pr| does not see.
    double mae = 0, ymin = y_[ex[0]], ymax = ymin;
    for (uint32_t r = 0; r < n; ++r) {
      const double* x = input(ex[r]);
      double pr = w[0];
      for (const uint32_t j : s.cols) pr += w[j + 1] * x[j];
      const double y = y_[ex[r]];
      mae += std::fabs(y - pr);
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
    mae /= dn;
    if (mae <= kExactFit * (ymax - ymin)) mae = 0.0;
    if (opt_.prune_error == PruneError::training) return mae;
    // M5's estimate of the error on unseen cases: (n + v) / (n - v) times
    // the training error, v = parameters of the model; with n <= v the
    // model is unsupported by data and its estimate is infinite.
    const double v = static_cast<double>(q + 1);
    return dn > v ? mae * (dn + v) / (dn - v) : kInf;
  }

  // A dirty node is refitted when the tree is exact, when it was never
  // fitted, or once its examples grew by split_recheck since its last fit;
  // otherwise it keeps its model and error estimate (a lazy tree's choice,
  // like its split checks).
  bool refit_due(const Node& nd) const { return nd.extra.fitted_n == 0 || due_again(nd.n, nd.extra.fitted_n); }

  void finalize() {
    const size_t m = nodes_.size();
    const uint32_t stride = p_ + 1;
    // Inputs tested in each subtree, bottom-up over the changed nodes (the
    // others' subtrees did not change); leaves test none.
    const uint32_t words = (p_ + 63) / 64;
    auto& refs = refs_;
    if (!opt_.all_inputs) {
      refs.resize(m * words, 0);
      const std::vector<uint32_t>& changed = dirty_nodes();
      for (size_t d = changed.size(); d-- > 0;) {
        const uint32_t i = changed[d];
        const auto& nd = nodes_[i];
        uint64_t* r = refs.data() + static_cast<size_t>(i) * words;
        if (nd.leaf()) {
          std::fill(r, r + words, 0);
          continue;
        }
        const uint64_t* a = refs.data() + static_cast<size_t>(nd.left) * words;
        const uint64_t* b = refs.data() + static_cast<size_t>(nd.right) * words;
        for (uint32_t k = 0; k < words; ++k) r[k] = a[k] | b[k];
        const uint32_t f = static_cast<uint32_t>(nd.split.feature);
        r[f / 64] |= uint64_t{1} << (f % 64);
      }
    }
    // Refit changed nodes and redo M5 pruning bottom-up (§4.1.1): a subtree
    // becomes its node's linear model where that model's estimated error is
    // no larger than the subtree's (children weighted by their examples).
    auto& fresh = fresh_coef_.v;  // models of this round's refitted nodes
    fresh.clear();
    auto ref_of = [&](size_t i) { return opt_.all_inputs ? nullptr : refs.data() + i * words; };
    const std::vector<uint32_t>& dirty = dirty_nodes();
    for (size_t d = dirty.size(); d-- > 0;) {
      const uint32_t i = dirty[d];
      auto& nd = nodes_[i];
      M5Extra& x = nd.extra;
      x.refit = refit_due(nd);
      if (x.refit) {
        x.fresh = static_cast<uint32_t>(fresh.size() / stride);
        fresh.resize(fresh.size() + stride);
        x.lm_est = fit(i, ref_of(i), fresh.data() + static_cast<size_t>(x.fresh) * stride);
        x.fitted_n = nd.n;
      }
      if (nd.leaf()) {
        x.stop = true;
        x.est = x.lm_est;
        continue;
      }
      const auto& f = nodes_[nd.left];
      const auto& t = nodes_[nd.right];
      const double sub =
          (f.count() * f.extra.est + t.count() * t.extra.est) / static_cast<double>(nd.count());
      x.stop = opt_.prune && x.lm_est <= sub;
      x.est = x.stop ? x.lm_est : sub;
    }
    // Only the models queries reach are kept: a refitted node's from this
    // round, another one's from the last query arrays, and a node that was
    // hidden under a pruned ancestor is refitted (same data, same model in
    // an exact tree).
    auto& hot = next_hot_.v;
    hot.clear();
    auto& shown = next_visible_.v;
    shown.clear();
    build_query(q_, [this](uint32_t i) { return nodes_[i].extra.stop; },
                [&](uint32_t i) {
                  const M5Extra& x = nodes_[i].extra;
                  const size_t at = hot.size();
                  hot.resize(at + stride);
                  if (nodes_[i].dirty && x.refit)
                    std::copy_n(fresh.data() + static_cast<size_t>(x.fresh) * stride, stride, hot.data() + at);
                  else if (x.model != kNoModel)
                    std::copy_n(hot_coef_.data() + static_cast<size_t>(x.model) * stride, stride, hot.data() + at);
                  else
                    fit(i, ref_of(i), hot.data() + at);
                  shown.push_back(i);
                  return static_cast<uint32_t>(at / stride);
                });
    // The last round's visible nodes lose their slots, this round's get theirs.
    for (uint32_t i : visible_)
      if (i < m) nodes_[i].extra.model = kNoModel;  // a batch rebuild may have fewer nodes
    for (size_t r = 0; r < shown.size(); ++r) nodes_[shown[r]].extra.model = static_cast<uint32_t>(r);
    visible_.assign(shown.begin(), shown.end());
    hot_coef_.assign(hot.begin(), hot.end());
  }

  M5Options opt_;
  std::vector<txtree::QNode> q_;   // query side
  std::vector<double> hot_coef_;   // one model per query leaf: w0, w_1..w_p
  std::vector<uint32_t> visible_;  // the build nodes of those leaves, in slot order
  txtree::Scratch<double> fresh_coef_, next_hot_;
  txtree::Scratch<uint32_t> next_visible_;
  txtree::Scratch<Entry> entries_;
  txtree::Scratch<Sums> prefix_;
  std::vector<uint64_t> refs_;     // per node id: the inputs tested in its subtree
  FitScratch fit_;
};

M5Options options_from(const tx::Context& ctx) {
  const tx::Params& p = ctx.params();
  M5Options o;
  o.tree = txtree::settings_from(ctx);
  o.ridge = p.get_real("ridge");
  o.all_inputs = p.get_string("model_inputs") == "all";
  o.prune = p.get_bool("prune");
  o.prune_error = p.get_string("prune_error") == "training" ? PruneError::training : PruneError::estimated;
  return o;
}

class M5Tree final : public tx::Learner {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "m5_tree";
    i.version = "1.0.0";
    i.description =
        "Incremental M5 linear regression tree, the model learner of Continuous TEXPLORE (book "
        "§4.1.1; Quinlan 1992). Splits maximise the standard-deviation reduction over numeric "
        "(x > c) and categorical (x = c) tests, as the C4.5 tree does (§4.1); every node gets a "
        "least-squares linear model (Eigen, inputs standardised, a small ridge for stability); M5 "
        "pruning then goes up from the leaves and replaces a subtree by its node's model where "
        "that model's estimated error, the mean absolute training error times (n + v) / (n - v) "
        "with n examples and v parameters (infinite when n <= v), is no larger than the "
        "subtree's (its children's estimates weighted by their examples); prune_error: training "
        "compares the training errors themselves, as the book words it. Predicts one value with "
        "probability 1. Incremental like c45_tree: a node whose best split changes is rebuilt "
        "from there down, and only the changed nodes' models are refitted, so the result equals "
        "a batch build on the same examples. Departures: no M5 smoothing and no greedy dropping "
        "of model terms (the book describes neither); the book names no stopping rule, so a node "
        "splits while it has min_examples_to_split examples and varying outputs (M5's "
        "5%-of-root-deviation rule would make every node depend on the root's data) [CHOICE]; "
        "training errors below 1e-7 of a node's output range count as exact. feature_drop is "
        "drawn per node position as in c45_tree [CHOICE].";
    i.params = {
        tx::param::real("feature_drop", "0",
                        "Probability f that each input is left out of a node's split candidates "
                        "(book Alg. A.4, §4.2); the models still use every input. 0 for a single "
                        "tree; random_forest passes its own f. Unitless probability.")
            .range(0, 1),
        tx::param::uint32("min_examples_to_split", "4",
                           "A node with fewer training examples stays a leaf. 4 as in Weka's M5P "
                           "[CHOICE]. Count of examples.")
            .at_least(2),
        txtree::max_depth_param(),
        txtree::split_recheck_param(),
        tx::param::real("ridge", "1e-9",
                        "Ridge added to the diagonal of the standardised normal equations "
                        "(inputs scaled to unit variance, so it is relative). Keeps collinear or "
                        "scarce data solvable; large values bias the models. Unitless, >= 0.")
            .at_least(0),
        tx::param::string("model_inputs", "subtree",
                          "Inputs of a node's linear model: 'subtree' = those tested somewhere in "
                          "its subtree (Quinlan 1992; leaves of the grown tree are constants), "
                          "'all' = every input that varies in the node.")
            .one_of("subtree|all"),
        tx::param::boolean("prune", "true",
                           "Apply M5 pruning (book §4.1.1). false answers from the grown tree's "
                           "leaves, for comparison."),
        tx::param::string("prune_error", "estimated",
                          "The errors pruning compares: 'estimated' = Quinlan's estimate for "
                          "unseen cases, the mean absolute training error times (n + v) / (n - v) "
                          "(M5, Weka's M5P) [CHOICE]; 'training' = the mean absolute training "
                          "error itself, as the book's §4.1.1 words it (\"if the regression model "
                          "has smaller prediction error on the training set than the sub-tree\"), "
                          "which prunes far less on young trees (docs/results.md, Mountain Car).")
            .one_of("estimated|training"),
    };
    return i;
  }

  explicit M5Tree(const tx::Context& ctx) : core_(ctx.num_inputs(), options_from(ctx)) {}

  void update(const double* inputs, const double* outputs, uint32_t count) override {
    core_.update(inputs, outputs, count);
  }
  void predict(const double* input, std::vector<tx_outcome>& out) const override {
    out.clear();
    double v = 0;
    if (core_.predict_value(input, v)) out.push_back({v, 1.0});
  }
  bool sample(const double* input, tx::Rng&, double& out) const override {
    return core_.predict_value(input, out);
  }

 private:
  M5Core core_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(M5Tree)
