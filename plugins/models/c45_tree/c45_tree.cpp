// Incremental C4.5 decision tree (book §4.1, Fig. 4.1; Quinlan 1986): the
// discrete learner of TEXPLORE's random forests (Alg. A.4).
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "../tree_common/incremental_tree.hpp"
#include "texplore/sdk.hpp"

namespace {

// Gains below this (nats) are rounding noise, not information.
constexpr double kMinGain = 1e-9;

constexpr uint32_t kNoLeaf = 0xffffffffu;

struct C45Extra {
  uint32_t leaf = kNoLeaf;  // a leaf's payload in leaves_ (since the last finalize)
};

class C45Core : public txtree::TreeBase<C45Core, C45Extra> {
  using Base = txtree::TreeBase<C45Core, C45Extra>;
  friend Base;

 public:
  C45Core(uint32_t p, const txtree::Settings& s) : Base(p, s) {}

  void predict(const double* x, std::vector<tx_outcome>& out) const {
    out.clear();
    if (q_.empty()) return;
    const Leaf& l = leaves_[txtree::descend(q_.data(), x)];
    out.insert(out.end(), outcomes_.begin() + l.offset, outcomes_.begin() + l.offset + l.count);
  }

  // One uniform draw per call, whatever the leaf, so a stream's use does not
  // depend on the tree's shape.
  bool sample(const double* x, tx::Rng& rng, double& v) const {
    if (q_.empty()) return false;
    const Leaf& l = leaves_[txtree::descend(q_.data(), x)];
    if (l.count == 0) return false;
    const double u = rng.uniform();
    const uint32_t last = l.offset + l.count - 1;
    for (uint32_t j = l.offset; j < last; ++j) {
      if (u < cum_[j]) {
        v = outcomes_[j].value;
        return true;
      }
    }
    v = outcomes_[last].value;
    return true;
  }

 private:
  struct Leaf {
    uint32_t offset = 0, count = 0;
  };
  struct Cat {  // a categorical candidate, scored
    double e_a, e_b, t;
    uint32_t n;
  };

  // Outputs are classes: exact values, numbered in order of first arrival.
  void on_add(uint32_t k) {
    const double y = y_[k];
    auto it = std::lower_bound(by_value_.begin(), by_value_.end(), y,
                               [](const std::pair<double, uint32_t>& a, double v) { return a.first < v; });
    uint32_t c;
    if (it != by_value_.end() && it->first == y) {
      c = it->second;
    } else {
      c = static_cast<uint32_t>(class_value_.size());
      class_value_.push_back(y);
      by_value_.insert(it, {y, c});
    }
    cls_.push_back(c);
    while (xlogx_.size() <= num_examples()) {
      const double n = static_cast<double>(xlogx_.size());
      xlogx_.push_back(n > 0 ? n * std::log(n) : 0.0);
    }
  }

  // n * entropy of a count vector over the node's classes (in nats).
  double n_entropy(uint32_t n, const uint32_t* counts) const {
    double s = xlogx_[n];
    for (uint32_t c : present_.v) s -= xlogx_[counts[c]];
    return s;
  }
  double n_entropy_rest(uint32_t n, const uint32_t* total, const uint32_t* part) const {
    double s = xlogx_[n];
    for (uint32_t c : present_.v) s -= xlogx_[total[c] - part[c]];
    return s;
  }

  // Best information-gain split (§4.1) over numeric (x > v) and categorical
  // (x = v) tests of the candidate inputs; invalid when none gains. Per
  // input, one pass over its ordered list counts each run of equal values:
  // at a run's end the counts so far score the numeric test there, the
  // run's counts its categorical test. Numeric tests are considered as they
  // come and the categorical ones after them, in value order, so the
  // candidates, their scores and their order are those of a scan of all
  // numeric tests followed by one of all categorical tests.
  txtree::Split find(const uint32_t* const* sorted, uint32_t n, const uint8_t* mask, const txtree::Test&) {
    const uint32_t* idx = sorted[0];
    const size_t K = class_value_.size();
    auto& tot = total_.v;
    auto& left = left_.v;
    auto& run = run_.v;
    auto& present = present_.v;
    if (tot.size() < K) tot.resize(K, 0);
    if (left.size() < K) left.resize(K, 0);
    if (run.size() != 3 * K) run.assign(3 * K, 0);  // the parity arrays are zero between calls
    present.clear();
    uint32_t* const even = run.data();
    uint32_t* const odd = even + K;
    uint32_t* const grp = odd + K;
    if (K <= 4 * static_cast<size_t>(n)) {
      // Class counts by position parity, then the classes found in id order.
      for (uint32_t r = 0; r + 1 < n; r += 2) {
        ++even[cls_[idx[r]]];
        ++odd[cls_[idx[r + 1]]];
      }
      if (n & 1) ++even[cls_[idx[n - 1]]];
      for (uint32_t c = 0; c < K; ++c) {
        const uint32_t t = even[c] + odd[c];
        if (t == 0) continue;
        tot[c] = t;
        even[c] = odd[c] = 0;
        present.push_back(c);
      }
    } else {
      for (uint32_t r = 0; r < n; ++r)
        if (tot[cls_[idx[r]]]++ == 0) present.push_back(cls_[idx[r]]);
      std::sort(present.begin(), present.end());
    }
    txtree::Split best;
    if (present.size() >= 2) {  // present is in id order: the canonical summation order
      const double parent = n_entropy(n, tot.data());
      const double inv_n = 1.0 / n;
      auto consider = [&](double e_a, double e_b, int32_t f, bool cat, double t, uint32_t n_true) {
        const double gain = (parent - e_a - e_b) * inv_n;
        if (gain > kMinGain && (!best.valid() || gain > best.score))
          best = {f, cat, t, gain, n_true};
      };
      // A run's counts go to two arrays by position parity (consecutive
      // increments of one class then do not wait on each other) and are
      // summed into `grp` at its end.
      auto& cats = cats_.v;
      const size_t stride = p_;
      for (uint32_t f = 0; f < p_; ++f) {
        if (!mask[f]) continue;
        const uint32_t* l = sorted[f];
        const double* xf = x_.data() + f;
        if (xf[l[0] * stride] == xf[l[n - 1] * stride]) continue;  // one value: no test
        const int32_t fi = static_cast<int32_t>(f);
        cats.clear();
        // Closes the run [a, b) of value v (first) ... w (last); `last`:
        // no numeric test after it.
        auto close = [&](uint32_t a, uint32_t b, double v, double w, bool last) {
          for (uint32_t c : present) {
            grp[c] = even[c] + odd[c];
            even[c] = odd[c] = 0;
            left[c] += grp[c];
          }
          if (!last)  // x > w at the boundary after the run
            consider(n_entropy(b, left.data()), n_entropy_rest(n - b, tot.data(), left.data()), fi,
                     false, w, n - b);
          cats.push_back({n_entropy(b - a, grp), n_entropy_rest(n - (b - a), tot.data(), grp), v, b - a});
        };
        uint32_t a = 0;
        double v = xf[l[0] * stride], w = v;
        for (uint32_t r = 0; r < n; ++r) {
          const uint32_t k = l[r];
          const double x = xf[k * stride];
          if (x != v) {
            close(a, r, v, w, false);
            a = r;
            v = x;
          }
          w = x;
          ++((r & 1) ? odd : even)[cls_[k]];
        }
        close(a, n, v, w, true);
        for (uint32_t c : present) left[c] = 0;
        for (const Cat& c : cats) consider(c.e_a, c.e_b, fi, true, c.t, c.n);  // x = v
      }
    }
    for (uint32_t c : present) tot[c] = 0;
    return best;
  }

  // Leaves predict the ratio of the outputs that reached them (Fig. 4.1),
  // outcomes sorted by value. An update rewrites only what changed: its
  // path's leaf payload (in place, or at the end when the leaf gained a
  // class) and moved thresholds; a rebuilt subtree is appended to the query
  // array and its old root becomes a jump there. The arrays are rebuilt
  // (unchanged leaves' payloads copied) when the abandoned query nodes
  // outnumber the live ones, or when several subtrees were rebuilt at once.
  void finalize() {
    const auto as_leaf = [](uint32_t) { return false; };
    const auto& rb = rebuilt();
    bool full = q_.empty() || rb.size() > 1;
    for (const Rebuilt& r : rb) full = full || r.old_q == kNone;
    if (!full) {
      for (uint32_t i : dirty_nodes()) {
        Node& nd = nodes_[i];
        if (nd.q == kNone) continue;  // fresh: emitted below
        if (nd.leaf())
          nd.extra.leaf = write_leaf(i, &leaves_[nd.extra.leaf]);
        else
          q_[nd.q].threshold = nd.split.threshold;
      }
      for (const Rebuilt& r : rb) {
        const uint32_t to = static_cast<uint32_t>(q_.size());
        emit_query(q_, r.node, as_leaf, [this](uint32_t i) {
          nodes_[i].extra.leaf = write_leaf(i, nullptr);
          return nodes_[i].extra.leaf;
        });
        make_jump(q_, r.old_q, to);
        abandoned_ += r.old_size;
      }
      if (abandoned_ <= q_.size() / 2) return;
    }
    abandoned_ = 0;
    auto& old_outcomes = old_outcomes_.v;
    auto& old_cum = old_cum_.v;
    auto& old_leaves = old_leaves_.v;
    old_outcomes.swap(outcomes_);
    old_cum.swap(cum_);
    old_leaves.swap(leaves_);
    leaves_.clear();
    outcomes_.clear();
    cum_.clear();
    build_query(q_, as_leaf, [&](uint32_t i) {
      Node& nd = nodes_[i];
      if (nd.dirty || nd.extra.leaf == kNoLeaf || nd.extra.leaf >= old_leaves.size()) {
        nd.extra.leaf = write_leaf(i, nullptr);
      } else {
        const Leaf o = old_leaves[nd.extra.leaf];
        Leaf l{static_cast<uint32_t>(outcomes_.size()), o.count};
        outcomes_.insert(outcomes_.end(), old_outcomes.begin() + o.offset, old_outcomes.begin() + o.offset + o.count);
        cum_.insert(cum_.end(), old_cum.begin() + o.offset, old_cum.begin() + o.offset + o.count);
        leaves_.push_back(l);
        nd.extra.leaf = static_cast<uint32_t>(leaves_.size() - 1);
      }
      return nd.extra.leaf;
    });
  }

  // Leaf i's distribution, written over `slot` when it has room, otherwise
  // appended as a new leaf payload; returns the payload's index.
  uint32_t write_leaf(uint32_t i, Leaf* slot) {
    const Node& nd = nodes_[i];
    auto& tot = total_.v;
    auto& present = present_.v;
    if (tot.size() < class_value_.size()) tot.resize(class_value_.size(), 0);
    present.clear();
    const uint32_t* ex = leaf_examples(nd);
    for (uint32_t r = 0; r < nd.n; ++r)
      if (tot[cls_[ex[r]]]++ == 0) present.push_back(cls_[ex[r]]);
    std::sort(present.begin(), present.end(),
              [this](uint32_t a, uint32_t b) { return class_value_[a] < class_value_[b]; });
    const uint32_t count = static_cast<uint32_t>(present.size());
    uint32_t at;
    if (slot != nullptr && count <= slot->count) {
      at = slot->offset;
    } else {
      at = static_cast<uint32_t>(outcomes_.size());
      outcomes_.resize(at + count);
      cum_.resize(at + count);
    }
    const double n = nd.count();
    double acc = 0;
    for (uint32_t r = 0; r < count; ++r) {
      const uint32_t c = present[r];
      const double prob = tot[c] / n;
      outcomes_[at + r] = {class_value_[c], prob};
      acc += prob;
      cum_[at + r] = acc;
      tot[c] = 0;
    }
    if (slot != nullptr) {
      *slot = {at, count};
      return static_cast<uint32_t>(slot - leaves_.data());
    }
    leaves_.push_back({at, count});
    return static_cast<uint32_t>(leaves_.size() - 1);
  }

  std::vector<double> class_value_;                   // class id -> output value
  std::vector<std::pair<double, uint32_t>> by_value_; // sorted, for lookup
  std::vector<uint32_t> cls_;                         // class id of each example
  std::vector<double> xlogx_;                         // c * log(c)
  // Query side.
  std::vector<txtree::QNode> q_;
  std::vector<Leaf> leaves_;
  std::vector<tx_outcome> outcomes_;
  std::vector<double> cum_;
  size_t abandoned_ = 0;  // query nodes only old jumps lead to
  // Working memory (kept zeroed between uses).
  txtree::Scratch<uint32_t> total_, left_, run_, present_;
  txtree::Scratch<tx_outcome> old_outcomes_;
  txtree::Scratch<double> old_cum_;
  txtree::Scratch<Leaf> old_leaves_;
  txtree::Scratch<Cat> cats_;
};

class C45Tree final : public tx::Learner {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "c45_tree";
    i.version = "1.0.0";
    i.description =
        "Incremental C4.5 decision tree, TEXPLORE's discrete model learner (book §4.1, Fig. 4.1; "
        "Quinlan 1986). Splits maximise information gain over both numeric tests (x > c) and "
        "categorical tests (x = c) of every input; each leaf predicts the ratio of the training "
        "outputs that reached it, as a distribution over those exact values. Incremental as the "
        "book describes: a new example walks the tree, and where it changes a node's best split "
        "the subtree is rebuilt from that node down, otherwise only leaf statistics change; the "
        "result always equals a batch build on the same examples (all examples are kept). "
        "Departures: no gain ratio, pruning or missing-value handling (the book names information "
        "gain and no pruning); thresholds are observed values (x > v, v the largest value on the "
        "false side); equal gains go to the lower input index, numeric before categorical, lower "
        "threshold. feature_drop (Alg. A.4's f) is drawn per node position from the seed and the "
        "node's path, so a position keeps its candidate inputs for the tree's lifetime, and if "
        "every input was dropped one stays [CHOICE]. min_examples_to_split and max_depth are not "
        "given by the book [CHOICE].";
    i.params = {
        tx::param::real("feature_drop", "0",
                        "Probability f that each input is left out of a node's split candidates "
                        "(book Alg. A.4, §4.2). 0 for a single tree; random_forest passes its own f "
                        "(0.2 in the book, §5.1.1). Unitless probability.")
            .range(0, 1),
        tx::param::uint32("min_examples_to_split", "2",
                           "A node with fewer training examples stays a leaf. 2 splits as soon as "
                           "two examples disagree, so leaves refine down to single states (§4.1) "
                           "[CHOICE]. Count of examples.")
            .at_least(2),
        txtree::max_depth_param(),
        txtree::split_recheck_param(),
    };
    return i;
  }

  explicit C45Tree(const tx::Context& ctx) : core_(ctx.num_inputs(), txtree::settings_from(ctx)) {}

  void update(const double* inputs, const double* outputs, uint32_t count) override {
    core_.update(inputs, outputs, count);
  }
  void predict(const double* input, std::vector<tx_outcome>& out) const override {
    core_.predict(input, out);
  }
  bool sample(const double* input, tx::Rng& rng, double& out) const override {
    return core_.sample(input, rng, out);
  }

 private:
  C45Core core_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(C45Tree)
