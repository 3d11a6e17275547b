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
  double lm_est = 0;           // estimated error of the node's linear model
  double est = 0;              // estimated error of the node as pruned
  uint32_t model = kNoModel;   // its model's slot in hot_coef_ when queries reach it
  uint32_t fresh = 0;          // its model's slot among this round's refits (dirty nodes)
  bool stop = false;           // queries stop here: a leaf, or a subtree pruned to its model
};

struct M5Options {
  txtree::Settings tree;
  double ridge = 1e-9;
  bool all_inputs = false;
  bool prune = true;
};

// Work memory for the fits, not copied with the tree; the design matrix
// lives in a buffer that only grows, so refits do not allocate.
struct FitScratch {
  std::vector<double> zbuf;
  Eigen::VectorXd ybuf;
  Eigen::MatrixXd a;
  Eigen::VectorXd b, beta;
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

  void on_add(uint32_t) {}

  static double sd_of(double n, double s1, double s2) {
    return std::sqrt(std::max(0.0, (s2 - s1 * s1 / n) / n));
  }

  // Best standard-deviation-reduction split (§4.1.1, M5) over numeric and
  // categorical tests of the candidate inputs. Sums run over the examples
  // ordered by (value, example index), a canonical order.
  txtree::Split find(const uint32_t* const* sorted, uint32_t n, const uint8_t* mask) {
    const uint32_t* idx = sorted[0];
    double ymin = y_[idx[0]], ymax = ymin;
    for (uint32_t r = 1; r < n; ++r) {
      ymin = std::min(ymin, y_[idx[r]]);
      ymax = std::max(ymax, y_[idx[r]]);
    }
    txtree::Split best;
    if (ymin == ymax) return best;
    const double shift = 0.5 * (ymin + ymax), floor_sdr = kMinSdr * (ymax - ymin);
    const double dn = n;
    auto& e = entries_.v;
    e.resize(n);
    for (uint32_t f = 0; f < p_; ++f) {
      if (!mask[f]) continue;
      const uint32_t* l = sorted[f];
      for (uint32_t r = 0; r < n; ++r) e[r] = {input(l[r])[f], y_[l[r]] - shift};
      if (e.front().x == e.back().x) continue;
      double s1 = 0, s2 = 0;
      for (const Entry& t : e) s1 += t.y, s2 += t.y * t.y;
      const double sd_all = sd_of(dn, s1, s2);
      const int32_t fi = static_cast<int32_t>(f);
      auto consider = [&](double na, double a1, double a2, bool cat, double t, uint32_t n_true) {
        const double nb = dn - na;
        const double sdr = sd_all - (na * sd_of(na, a1, a2) + nb * sd_of(nb, s1 - a1, s2 - a2)) / dn;
        if (sdr > floor_sdr && (!best.valid() || sdr > best.score)) best = {fi, cat, t, sdr, n_true};
      };
      double a1 = 0, a2 = 0;
      for (uint32_t r = 0; r + 1 < n; ++r) {  // x > v
        a1 += e[r].y;
        a2 += e[r].y * e[r].y;
        if (e[r].x == e[r + 1].x) continue;
        consider(r + 1, a1, a2, false, e[r].x, n - (r + 1));  // the prefix is the false branch
      }
      for (uint32_t a = 0; a < n;) {  // x = v
        uint32_t b = a;
        double r1 = 0, r2 = 0;
        while (b < n && e[b].x == e[a].x) r1 += e[b].y, r2 += e[b].y * e[b].y, ++b;
        consider(b - a, r1, r2, true, e[a].x, b - a);
        a = b;
      }
    }
    return best;
  }

  // Least squares on standardised inputs with a small ridge, over the node's
  // examples in range order (canonical). M5's restriction: only inputs
  // tested somewhere in the subtree, unless all_inputs. Returns the mean
  // absolute training error; writes w0..wp at `w`.
  double fit(uint32_t i, const uint64_t* refs, double* w) {
    const Node& nd = nodes_[i];
    const uint32_t n = nd.count();
    const double dn = n;
    auto& s = fit_;
    s.cols.clear();
    for (uint32_t j = 0; j < p_; ++j) {
      if (refs && !((refs[j / 64] >> (j % 64)) & 1u)) continue;
      const double v0 = input(perm_[nd.begin])[j];
      bool varies = false;
      for (uint32_t r = nd.begin + 1; r < nd.end && !varies; ++r) varies = input(perm_[r])[j] != v0;
      if (varies) s.cols.push_back(j);
    }
    double ybar = 0;
    for (uint32_t r = nd.begin; r < nd.end; ++r) ybar += y_[perm_[r]];
    ybar /= dn;
    std::fill(w, w + p_ + 1, 0.0);
    w[0] = ybar;
    const Eigen::Index q = static_cast<Eigen::Index>(s.cols.size());
    if (q > 0) {
      s.mu.assign(s.cols.size(), 0.0);
      s.sd.assign(s.cols.size(), 0.0);
      for (uint32_t r = nd.begin; r < nd.end; ++r)
        for (Eigen::Index c = 0; c < q; ++c) s.mu[c] += input(perm_[r])[s.cols[c]];
      for (auto& m : s.mu) m /= dn;
      if (s.zbuf.size() < static_cast<size_t>(n) * q) s.zbuf.resize(static_cast<size_t>(n) * q);
      if (s.ybuf.size() < n) s.ybuf.resize(n);
      Eigen::Map<Eigen::MatrixXd> z(s.zbuf.data(), n, q);
      auto y = s.ybuf.head(n);
      for (uint32_t r = nd.begin; r < nd.end; ++r) {
        const double* x = input(perm_[r]);
        for (Eigen::Index c = 0; c < q; ++c) z(r - nd.begin, c) = x[s.cols[c]] - s.mu[c];
        y(r - nd.begin) = y_[perm_[r]] - ybar;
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
      s.beta = s.a.ldlt().solve(s.b);
      for (Eigen::Index c = 0; c < q; ++c) {
        const double wc = s.beta(c) / s.sd[c];
        w[s.cols[c] + 1] = wc;
        w[0] -= wc * s.mu[c];
      }
    }
    double mae = 0, ymin = y_[perm_[nd.begin]], ymax = ymin;
    for (uint32_t r = nd.begin; r < nd.end; ++r) {
      const double* x = input(perm_[r]);
      double pr = w[0];
      for (uint32_t j = 0; j < p_; ++j) pr += w[j + 1] * x[j];
      const double y = y_[perm_[r]];
      mae += std::fabs(y - pr);
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
    mae /= dn;
    if (mae <= kExactFit * (ymax - ymin)) mae = 0.0;
    // M5's estimate of the error on unseen cases: (n + v) / (n - v) times
    // the training error, v = parameters of the model; with n <= v the
    // model is unsupported by data and its estimate is infinite.
    const double v = static_cast<double>(q + 1);
    return dn > v ? mae * (dn + v) / (dn - v) : kInf;
  }

  void finalize() {
    const size_t m = nodes_.size();
    const uint32_t stride = p_ + 1;
    // Inputs tested in each subtree, bottom-up (children follow parents).
    const uint32_t words = (p_ + 63) / 64;
    auto& refs = refs_.v;
    if (!opt_.all_inputs) {
      refs.assign(m * words, 0);
      for (size_t i = m; i-- > 0;) {
        const auto& nd = nodes_[i];
        if (nd.leaf()) continue;
        uint64_t* r = refs.data() + i * words;
        const uint64_t* a = refs.data() + (i + 1) * words;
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
    for (size_t i = m; i-- > 0;) {
      auto& nd = nodes_[i];
      if (!nd.dirty) continue;
      M5Extra& x = nd.extra;
      x.fresh = static_cast<uint32_t>(fresh.size() / stride);
      fresh.resize(fresh.size() + stride);
      x.lm_est = fit(static_cast<uint32_t>(i), ref_of(i), fresh.data() + static_cast<size_t>(x.fresh) * stride);
      if (nd.leaf()) {
        x.stop = true;
        x.est = x.lm_est;
        continue;
      }
      const auto& f = nodes_[i + 1];
      const auto& t = nodes_[nd.right];
      const double sub =
          (f.count() * f.extra.est + t.count() * t.extra.est) / static_cast<double>(nd.count());
      x.stop = opt_.prune && x.lm_est <= sub;
      x.est = x.stop ? x.lm_est : sub;
    }
    // Only the models queries reach are kept: a refitted node's from this
    // round, an unchanged one's from the last query arrays, and a node that
    // was hidden under a pruned ancestor is refitted (same data, same model).
    auto& hot = next_hot_.v;
    hot.clear();
    auto& where = model_of_.v;
    where.assign(m, kNoModel);
    build_query(q_, [this](uint32_t i) { return nodes_[i].extra.stop; },
                [&](uint32_t i) {
                  const M5Extra& x = nodes_[i].extra;
                  const size_t at = hot.size();
                  hot.resize(at + stride);
                  if (nodes_[i].dirty)
                    std::copy_n(fresh.data() + static_cast<size_t>(x.fresh) * stride, stride, hot.data() + at);
                  else if (x.model != kNoModel)
                    std::copy_n(hot_coef_.data() + static_cast<size_t>(x.model) * stride, stride, hot.data() + at);
                  else
                    fit(i, ref_of(i), hot.data() + at);
                  where[i] = static_cast<uint32_t>(at / stride);
                  return where[i];
                });
    for (size_t i = 0; i < m; ++i) nodes_[i].extra.model = where[i];
    hot_coef_.assign(hot.begin(), hot.end());
  }

  M5Options opt_;
  std::vector<txtree::QNode> q_;   // query side
  std::vector<double> hot_coef_;   // one model per query leaf: w0, w_1..w_p
  txtree::Scratch<double> fresh_coef_, next_hot_;
  txtree::Scratch<uint32_t> model_of_;
  txtree::Scratch<Entry> entries_;
  txtree::Scratch<uint64_t> refs_;
  FitScratch fit_;
};

M5Options options_from(const tx::Context& ctx) {
  const tx::Params& p = ctx.params();
  M5Options o;
  o.tree.feature_drop = p.get_real("feature_drop");
  o.tree.min_examples_to_split = static_cast<uint32_t>(p.get_int("min_examples_to_split"));
  o.tree.max_depth = static_cast<uint32_t>(p.get_int("max_depth"));
  o.tree.seed = ctx.seed();
  o.ridge = p.get_real("ridge");
  o.all_inputs = p.get_string("model_inputs") == "all";
  o.prune = p.get_bool("prune");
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
        "subtree's (its children's estimates weighted by their examples). Predicts one value with "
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
        tx::param::integer("min_examples_to_split", "4",
                           "A node with fewer training examples stays a leaf. 4 as in Weka's M5P "
                           "[CHOICE]. Count of examples.")
            .at_least(2),
        tx::param::integer("max_depth", "0",
                           "Deepest level that may still split (the root is level 0); 0 = no limit. "
                           "Count of levels.")
            .at_least(0),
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
    };
    return i;
  }

  explicit M5Tree(const tx::Context& ctx) : core_(ctx.num_inputs(), options_from(ctx)) {}

  std::unique_ptr<tx::Learner> clone() const override { return std::make_unique<M5Tree>(*this); }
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

TEXPLORE_PLUGIN("m5_tree", M5Tree)
