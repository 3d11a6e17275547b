// Incremental decision-tree growth shared by the c45_tree and m5_tree
// learner plugins (book §4.1 and §4.1.1). Header-only, SDK-only.
//
// The book's trees are "updated incrementally by checking at each node
// whether the new experience changes the optimal split in the tree. If it
// does, the tree is re-built from that node down" (§4.1). This core keeps
// every training example and maintains the invariant
//
//     every node's split == the best split of the examples that reach it,
//     every leaf is a leaf because its examples have no acceptable split,
//
// so the incremental tree is, by induction, the tree a batch build on the
// same examples produces. Two things make "the best split" a function of the
// node's example multiset alone, not of arrival order:
//   * candidates are scanned in a canonical order (features ascending, the
//     examples sorted by (value, example index)) and ties keep the first, so
//     floating-point sums are always formed in the same order;
//   * the random input dropping (Alg. A.4's f) is drawn from a generator
//     seeded by a hash of (tree seed, path from the root), never from a
//     running stream. A running stream, or a rebuild counter in the hash,
//     would re-draw the candidate set at every check, so the same data would
//     give different trees incrementally and in batch, and an unchanged node
//     would look "changed" on almost every example and be rebuilt for
//     nothing. With the path hash, a node position keeps its candidate set
//     for the tree's lifetime; different trees (seeds) draw different sets.
//
// Storage: examples in one row-major array; nodes with stable ids and
// explicit children (the root is id 0; a rebuilt subtree's root keeps the
// replaced node's id, its other nodes reuse freed ids); each leaf's example
// indices a slot of one pool array, so a node's examples are its leaves'
// lists in preorder (false branch first), the order a batch build leaves
// them in. An update touches its path and any rebuilt subtree, never every
// node. Queries walk a separate compact array of 16-byte nodes (QNode) that
// the derived class keeps up to date after each update.
//
// Exact trees (split_recheck 0) never sort during an update: each input
// keeps all examples ordered by (value, index); a node's ordered lists are
// its parent's filtered by the parent's test (down the insertion path) or
// stably partitioned (during a rebuild). An update costs O(inputs x
// examples on the path). Lazy trees (split_recheck g > 0) keep no global
// order: a node due for its check sorts its own examples, once per g x n
// new ones, so an update costs O(inputs x log n / g) per node of its path.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace txtree {

// A vector that is not copied with its owner: per-update working memory.
template <class T>
struct Scratch {
  std::vector<T> v;
  Scratch() = default;
  Scratch(const Scratch&) {}
  Scratch& operator=(const Scratch&) { return *this; }
  Scratch(Scratch&&) noexcept = default;
  Scratch& operator=(Scratch&&) noexcept = default;
};

// A node's test, as stored in the tree.
struct Test {
  double threshold = 0.0;
  int32_t feature = -1;      // < 0: no test (a leaf)
  bool categorical = false;  // true: x == threshold; false: x > threshold

  bool valid() const { return feature >= 0; }
  bool test(const double* x) const {
    const double v = x[feature];
    return categorical ? v == threshold : v > threshold;
  }
};

// The outcome of a split search.
struct Split : Test {
  double score = 0.0;   // larger is better (information gain, SDR)
  uint32_t n_true = 0;  // examples that take the true branch

  Split() = default;
  Split(int32_t f, bool cat, double t, double s, uint32_t nt) : score(s), n_true(nt) {
    feature = f;
    categorical = cat;
    threshold = t;
  }
};

struct Settings {
  uint32_t min_examples_to_split = 2;
  uint32_t max_depth = 0;  // 0 = unlimited
  double feature_drop = 0.0;
  double recheck = 0.0;  // 0: exact (every example re-checks its path); else see TreeBase::exact()
  uint64_t seed = 0;
};

// The growth settings both tree plugins take from their parameters
// (feature_drop, min_examples_to_split, max_depth) and their seed.
inline Settings settings_from(const tx::Context& ctx) {
  const tx::Params& p = ctx.params();
  Settings s;
  s.feature_drop = p.get_real("feature_drop");
  s.min_examples_to_split = p.get<uint32_t>("min_examples_to_split");
  s.max_depth = p.get<uint32_t>("max_depth");
  s.recheck = p.get_real("split_recheck");
  s.seed = ctx.seed();
  return s;
}

// The max_depth parameter, the same in both tree plugins.
inline tx::ParamDef max_depth_param() {
  return tx::param::uint32("max_depth", "0",
                            "Deepest level that may still split (the root is level 0); 0 = no limit. "
                            "Count of levels.")
      .at_least(0);
}

// The split_recheck parameter, the same in both tree plugins.
inline tx::ParamDef split_recheck_param() {
  return tx::param::real(
             "split_recheck", "0",
             "0 = the book's exact incremental tree (§4.1): every new example re-checks the best "
             "split of every node on its path, so the tree always equals a batch build, at a cost "
             "per update that grows with the examples held. g > 0: a node re-checks its split only "
             "once its examples grew by the fraction g since its last check (every example while "
             "it holds fewer than 1/g), so an update's cost stays nearly flat as experience grows; "
             "between checks examples follow the current splits [CHOICE, beyond the book]. "
             "Unitless fraction; 0.1 is a good start for long runs.")
      .range(0, 1);
}

// Query-side node. code >= 0: numeric test x[code] > threshold; code <= -2:
// categorical test x[-code-2] == threshold; code == -1: a leaf whose payload
// index is `next`. The false branch is the next node, the true branch `next`.
struct QNode {
  double threshold;
  int32_t code;
  uint32_t next;
};

inline uint32_t descend(const QNode* q, const double* x) {
  uint32_t i = 0;
  for (;;) {
    const QNode& n = q[i];
    if (n.code >= 0) {
      i = x[n.code] > n.threshold ? n.next : i + 1;
    } else if (n.code == -1) {
      return n.next;
    } else {
      i = x[-n.code - 2] == n.threshold ? n.next : i + 1;
    }
  }
}


// CRTP base. Derived provides:
//   using Extra = ...;                         per-node payload (POD)
//   void on_add(uint32_t k);                   example k was appended
//   Split find(const uint32_t* const* sorted, uint32_t n, const uint8_t* mask, const Test& hint);
//       sorted[j] lists the node's n examples ordered by (input j, index);
//       hint: the split this node position had before (or no test), which
//       may only speed the search up: the result must not depend on it
//   void finalize();                           rebuild query arrays; may read
//       dirty_nodes(), rebuilt() and structure_changed()
template <class Derived, class Extra>
class TreeBase {
 public:
  static constexpr uint32_t kNone = 0xffffffffu;

  // Nodes keep their id for their lifetime (the root is always 0); a
  // rebuilt subtree's root keeps the replaced node's id, its other nodes
  // reuse freed ids.
  struct Node {
    Test split;              // split.feature < 0: leaf
    uint64_t key = 0;        // path hash; seeds the node's candidate inputs
    uint32_t left = 0, right = 0;  // false and true branches
    uint32_t n = 0;          // examples that reach the node
    uint32_t checked = 0;    // n when its best split was last searched for
    uint32_t off = 0, cap = 0;  // a leaf's examples: pool_[off, off + n), room for cap
    uint32_t depth = 0;
    uint32_t q = kNone;      // for the derived class: its query node, if any
    bool dirty = false;      // examples changed since the last finalize()
    Extra extra{};
    bool leaf() const { return split.feature < 0; }
    uint32_t count() const { return n; }
  };
  // A subtree rebuilt in this update: its root's id and the query node the
  // replaced root had.
  struct Rebuilt {
    uint32_t node, old_q;
    uint32_t old_size;  // nodes of the replaced subtree
  };

  TreeBase(uint32_t num_inputs, const Settings& s) : p_(num_inputs), settings_(s) {}

  uint32_t num_inputs() const { return p_; }
  uint32_t num_examples() const { return static_cast<uint32_t>(y_.size()); }
  const double* input(uint32_t k) const { return x_.data() + static_cast<size_t>(k) * p_; }
  double output(uint32_t k) const { return y_[k]; }
  uint32_t num_nodes() const { return static_cast<uint32_t>(nodes_.size() - free_.size()); }

  // Adds `count` examples. A batch at least as large as what the tree
  // already holds is built from the root in one pass (cheaper, and by the
  // invariant above the same tree); otherwise each example is inserted.
  void update(const double* in, const double* out, uint32_t count) {
    tx::check_finite_examples(in, out, count, p_);
    if (count == 0) return;
    const uint32_t before = num_examples();
    // The pool holds each example once, plus room and garbage up to as much again twice.
    if (static_cast<uint64_t>(before) + count > std::numeric_limits<uint32_t>::max() / 8)
      throw tx::StateError("update: too many training examples for one tree");
    x_.insert(x_.end(), in, in + static_cast<size_t>(count) * p_);
    y_.insert(y_.end(), out, out + count);
    for (uint32_t k = before; k < before + count; ++k) self().on_add(k);
    if (count >= before) {
      auto& lists = exact() ? sorted_ : batch_sorted_.v;
      sort_all(lists);
      rebuild_all(lists);
      if (!exact()) lists = {};  // lazy trees sort a node's examples when it is checked
    } else {
      for (uint32_t k = before; k < before + count; ++k) {
        if (exact()) {
          // k is the largest index: it goes after every equal value.
          for (uint32_t j = 0; j < p_; ++j) {
            auto& l = sorted_[j];
            const double v = input(k)[j];
            l.insert(std::upper_bound(l.begin(), l.end(), v,
                                      [this, j](double a, uint32_t b) { return a < input(b)[j]; }),
                     k);
          }
        }
        insert(k);
      }
    }
    self().finalize();
    for (uint32_t i : dirty_) nodes_[i].dirty = false;
    dirty_.clear();
    rebuilt_.clear();
    structure_changed_ = false;
    if (garbage_ > pool_.size() / 2) compact_pool();
  }

 protected:
  Derived& self() { return static_cast<Derived&>(*this); }

  // Exact: every example re-checks the best split of every node on its
  // path (the book's §4.1). Otherwise a node re-checks once its examples
  // grew by the split_recheck fraction since its last check [CHOICE].
  bool exact() const { return settings_.recheck <= 0.0; }
  // A lazy node last checked (or fitted) at `since` examples is due again at
  // n: once it grew by the split_recheck fraction, every example below 1/g.
  bool due_again(uint32_t n, uint32_t since) const {
    return exact() || n >= since + std::max<double>(1.0, settings_.recheck * since);
  }

  // The nodes whose examples changed in this update, every parent before
  // its children; the subtrees rebuilt (in order); whether any was.
  const std::vector<uint32_t>& dirty_nodes() const { return dirty_; }
  const std::vector<Rebuilt>& rebuilt() const { return rebuilt_; }
  bool structure_changed() const { return structure_changed_; }

  // A leaf's examples in index order (nd.n of them).
  const uint32_t* leaf_examples(const Node& nd) const { return pool_.data() + nd.off; }
  // Node i's examples (nodes_[i].n of them): its leaves' lists in preorder
  // (false branch first), the order a batch build leaves them in. Valid
  // until the next call.
  const uint32_t* examples_of(uint32_t i) {
    const Node& top = nodes_[i];
    if (top.leaf()) return leaf_examples(top);
    auto& g = gathered_.v;
    gather(i, g);
    return g.data();
  }

  // Calls f(id) for the nodes of the subtree at i in preorder, false branch
  // first; a node for which skip(id) holds has its subtree skipped.
  template <class F, class Skip>
  void preorder(uint32_t i, F f, Skip skip) const {
    auto& stack = walk_.v;
    stack.clear();
    stack.push_back(i);
    while (!stack.empty()) {
      const uint32_t j = stack.back();
      stack.pop_back();
      f(j);
      const Node& nd = nodes_[j];
      if (nd.leaf() || skip(j)) continue;
      stack.push_back(nd.right);
      stack.push_back(nd.left);
    }
  }

  // Appends to `q` the query nodes of the subtree at `top` (preorder): a
  // node for which `as_leaf(i)` holds is emitted as a leaf with payload
  // `payload(i)` and its subtree is skipped; every emitted node's `q` is set.
  template <class AsLeaf, class Payload>
  void emit_query(std::vector<QNode>& q, uint32_t top, AsLeaf as_leaf, Payload payload) {
    auto& stack = qstack_.v;
    stack.clear();
    stack.push_back({top, -1});
    while (!stack.empty()) {
      const QueryItem it = stack.back();
      stack.pop_back();
      const uint32_t me = static_cast<uint32_t>(q.size());
      if (it.parent >= 0) q[static_cast<size_t>(it.parent)].next = me;
      Node& nd = nodes_[it.node];
      nd.q = me;
      if (nd.leaf() || as_leaf(it.node)) {
        q.push_back({0.0, -1, 0});
        const uint32_t pl = payload(it.node);
        q[me].next = pl;
        continue;
      }
      const int32_t code = nd.split.categorical ? -nd.split.feature - 2 : nd.split.feature;
      q.push_back({nd.split.threshold, code, 0});
      stack.push_back({nd.right, me});
      stack.push_back({nd.left, -1});
    }
  }
  // The whole query array.
  template <class AsLeaf, class Payload>
  void build_query(std::vector<QNode>& q, AsLeaf as_leaf, Payload payload) {
    q.clear();
    if (nodes_.empty()) return;
    emit_query(q, 0, as_leaf, payload);
  }
  // Query node `at` (a replaced subtree's root) becomes a jump to `to`: a
  // numeric test that every finite input passes (inputs are checked finite
  // before they reach a tree; a NaN query still ends at a valid old leaf).
  static void make_jump(std::vector<QNode>& q, uint32_t at, uint32_t to) {
    q[at] = {-std::numeric_limits<double>::infinity(), 0, to};
  }

  uint32_t p_;
  Settings settings_;
  std::vector<double> x_;      // row-major examples
  std::vector<double> y_;
  std::vector<Node> nodes_;    // by id; free_ lists the unused ids
  std::vector<uint32_t> free_;
  // Leaves' example lists, each a slot of pool_; a slot that outgrows its
  // room moves to the end (garbage_ counts the abandoned entries).
  std::vector<uint32_t> pool_;
  size_t garbage_ = 0;
  // Exact trees only, per input: all examples by (value, index).
  std::vector<std::vector<uint32_t>> sorted_;

 private:
  static uint64_t child_key(uint64_t key, bool true_branch) {
    return tx::derive_seed(key, true_branch ? 2 : 1);
  }
  uint64_t root_key() const { return tx::derive_seed(settings_.seed, 0x74726565ull); }

  void sort_all(std::vector<std::vector<uint32_t>>& lists) const {
    lists.resize(p_);
    for (uint32_t j = 0; j < p_; ++j) {
      auto& l = lists[j];
      l.resize(num_examples());
      std::iota(l.begin(), l.end(), 0u);
      std::sort(l.begin(), l.end(), [this, j](uint32_t a, uint32_t b) {
        const double xa = input(a)[j], xb = input(b)[j];
        return xa < xb || (xa == xb && a < b);
      });
    }
  }

  void touch(uint32_t i) {
    if (nodes_[i].dirty) return;
    nodes_[i].dirty = true;
    dirty_.push_back(i);
  }

  void gather(uint32_t i, std::vector<uint32_t>& out) const {
    out.clear();
    preorder(i, [&](uint32_t j) {
      const Node& nd = nodes_[j];
      if (nd.leaf()) out.insert(out.end(), pool_.data() + nd.off, pool_.data() + nd.off + nd.n);
    }, [](uint32_t) { return false; });
  }

  // Alg. A.4 / §4.2: each input leaves the node's candidate set with
  // probability f. If every input left, one chosen uniformly stays, so a
  // node position is never barred from splitting for the tree's lifetime.
  const uint8_t* draw_mask(uint64_t key) {
    auto& m = mask_.v;
    m.assign(p_, 1);
    if (settings_.feature_drop <= 0.0 || p_ == 0) return m.data();
    tx::Rng rng(key);
    bool any = false;
    for (uint32_t j = 0; j < p_; ++j) {
      m[j] = rng.bernoulli(settings_.feature_drop) ? 0 : 1;
      any = any || m[j];
    }
    if (!any) m[rng.index(p_)] = 1;
    return m.data();
  }

  bool may_split(uint32_t n, uint32_t depth) const {
    if (p_ == 0 || n < 2 || n < settings_.min_examples_to_split) return false;
    return settings_.max_depth == 0 || depth < settings_.max_depth;
  }

  Split evaluate(const uint32_t* const* sorted, uint32_t n, uint32_t depth, uint64_t key, const Test& hint) {
    if (!may_split(n, depth)) return {};
    return self().find(sorted, n, draw_mask(key), hint);
  }

  // A lazy tree's check at a node: its examples ex[0, n) ordered per input
  // by (value, index), in blocks of lists_block_.
  const uint32_t* const* sort_examples(const uint32_t* ex, uint32_t n) {
    auto& blk = lists_block_.v;
    blk.resize(static_cast<size_t>(n) * p_ + 1);
    auto& pairs = pairs_.v;
    pairs.resize(n);
    auto& lists = lists_.v;
    lists.resize(p_);
    for (uint32_t j = 0; j < p_; ++j) {
      for (uint32_t r = 0; r < n; ++r) pairs[r] = {input(ex[r])[j], ex[r]};
      std::sort(pairs.begin(), pairs.end());
      uint32_t* w = blk.data() + static_cast<size_t>(j) * n;
      for (uint32_t r = 0; r < n; ++r) w[r] = pairs[r].second;
      lists[j] = w;
    }
    return lists.data();
  }

  void rebuild_all(const std::vector<std::vector<uint32_t>>& sorted) {
    const uint32_t n = num_examples();
    dirty_.clear();
    rebuilt_.clear();
    nodes_.clear();
    free_.clear();
    pool_.clear();
    garbage_ = 0;
    Node root;
    root.n = n;
    root.key = root_key();
    nodes_.push_back(root);
    auto& lists = lists_.v;
    lists.resize(p_);
    for (uint32_t j = 0; j < p_; ++j) lists[j] = sorted[j].data();
    auto& ex = gathered_.v;
    ex.resize(n);
    std::iota(ex.begin(), ex.end(), 0u);
    build_subtree(0, nullptr, lists.data(), ex.data(), n);
  }

  // Walks example k down the tree (§4.1): at each node, if the best split
  // of its examples plus k is still its split, k follows it; otherwise the
  // subtree is rebuilt there. At a leaf only its statistics change unless k
  // makes a split worthwhile. A lazy tree skips the check at a node that is
  // not due (see exact()) and follows its split.
  void insert(uint32_t k) {
    const double* xk = input(k);
    auto& lists = lists_.v;  // exact: the current node's examples plus k, per input
    lists.resize(p_);
    if (exact())
      for (uint32_t j = 0; j < p_; ++j) lists[j] = sorted_[j].data();
    uint32_t i = 0, level = 0;
    for (;;) {
      Node& cur = nodes_[i];
      const uint32_t n = cur.n + 1;
      touch(i);
      const bool due = due_again(n, cur.checked);
      if (!due || !may_split(n, cur.depth)) {
        if (cur.leaf()) {
          append(k, i);
          return;
        }
        if (!due) {
          ++cur.n;
          i = cur.split.test(xk) ? cur.right : cur.left;
          continue;
        }
      }
      // The node's examples plus k: sorted here by a lazy tree, and what a
      // rebuild below starts from (gathered once).
      auto& ex = ord_in_.v;
      bool gathered = false;
      const uint32_t* const* node_lists = lists.data();
      if (!exact()) {
        gather(i, ex);
        ex.push_back(k);
        gathered = true;
        node_lists = sort_examples(ex.data(), n);
      }
      const Split best = evaluate(node_lists, n, cur.depth, cur.key, cur.split);
      cur.checked = n;
      if (!cur.leaf() && best.valid() && same_partition(cur, best, xk)) {
        cur.split.threshold = best.threshold;
        const bool side = cur.split.test(xk);
        const uint32_t child = side ? cur.right : cur.left;
        if (exact()) {
          // The child's ordered lists: this node's, filtered by its test. The
          // test is applied once per example (its examples plus k), then read
          // from `goes` for every list.
          const uint32_t m = nodes_[child].n + 1;
          uint8_t* goes = mark_node(cur.split, i, side);
          goes[k] = 1;
          auto& buf = level_[level & 1].v;
          buf.resize(static_cast<size_t>(m) * p_ + 1);  // +1: the filter's last store may be a spare one
          for (uint32_t j = 0; j < p_; ++j) {
            uint32_t* w = buf.data() + static_cast<size_t>(j) * m;
            const uint32_t* l = lists[j];
            uint32_t c = 0;
            for (uint32_t r = 0; r < n; ++r) {
              const uint32_t e = l[r];
              w[c] = e;
              c += goes[e];
            }
            lists[j] = w;
          }
          ++level;
        }
        ++cur.n;
        i = child;
        continue;
      }
      if (cur.leaf() && !best.valid()) {
        append(k, i);
        return;
      }
      if (!gathered) {
        gather(i, ex);
        ex.push_back(k);
      }
      build_subtree(i, &best, node_lists, ex.data(), n);
      return;
    }
  }

  // True when `best` sends the node's old examples where its current split
  // does. Numeric tests on one feature nest, so equal true-branch counts
  // mean equal sets; only the threshold may move (to k's value).
  bool same_partition(const Node& nd, const Split& best, const double* xk) const {
    if (best.feature != nd.split.feature || best.categorical != nd.split.categorical) return false;
    if (best.threshold == nd.split.threshold) return true;
    if (best.categorical) return false;
    const uint32_t old_true = nodes_[nd.right].n;
    return best.n_true - (best.test(xk) ? 1u : 0u) == old_true;
  }

  // Appends example k (the largest index yet) to leaf i's list.
  void append(uint32_t k, uint32_t i) {
    Node& nd = nodes_[i];
    if (nd.n == nd.cap) {
      const uint32_t cap = std::max<uint32_t>(4, 2 * nd.n);
      const size_t off = pool_.size();
      pool_.resize(off + cap);
      std::copy_n(pool_.data() + nd.off, nd.n, pool_.data() + off);
      garbage_ += nd.cap;
      nd.off = static_cast<uint32_t>(off);
      nd.cap = cap;
    }
    pool_[static_cast<size_t>(nd.off) + nd.n] = k;
    ++nd.n;
  }

  // Rewrites the pool with the leaves' lists in preorder and no room to spare.
  void compact_pool() {
    auto& fresh = pool_next_.v;
    fresh.clear();
    fresh.reserve(pool_.size() - garbage_);
    preorder(0, [&](uint32_t j) {
      Node& nd = nodes_[j];
      if (!nd.leaf()) return;
      const uint32_t off = static_cast<uint32_t>(fresh.size());
      fresh.insert(fresh.end(), pool_.data() + nd.off, pool_.data() + nd.off + nd.n);
      nd.off = off;
      nd.cap = nd.n;
    }, [](uint32_t) { return false; });
    pool_.swap(fresh);
    garbage_ = 0;
  }

  // goes[e] = (test(e) == side) for the examples ex[0, n); the other
  // entries are stale.
  uint8_t* mark(const Test& t, const uint32_t* ex, uint32_t n, bool side) {
    auto& g = goes_.v;
    if (g.size() < num_examples()) g.resize(num_examples());
    const double* x = x_.data() + t.feature;
    const size_t p = p_;
    const double v = t.threshold;
    if (t.categorical) {
      for (uint32_t r = 0; r < n; ++r) g[ex[r]] = (x[ex[r] * p] == v) == side;
    } else {
      for (uint32_t r = 0; r < n; ++r) g[ex[r]] = (x[ex[r] * p] > v) == side;
    }
    return g.data();
  }
  // The same for node i's examples.
  uint8_t* mark_node(const Test& t, uint32_t i, bool side) {
    uint8_t* g = mark(t, nullptr, 0, side);
    preorder(i, [&](uint32_t j) {
      const Node& nd = nodes_[j];
      if (nd.leaf()) mark(t, leaf_examples(nd), nd.n, side);
    }, [](uint32_t) { return false; });
    return g;
  }

  // Moves the entries e of l[0, n) with goes[e] == 0 to the front and the
  // others after them, both in their order; returns how many went first.
  // `spare` holds n + 1 entries.
  static uint32_t stable_partition(uint32_t* l, uint32_t n, const uint8_t* goes, uint32_t* spare) {
    uint32_t f = 0, t = 0;
    for (uint32_t r = 0; r < n; ++r) {
      const uint32_t e = l[r];
      const uint32_t g = goes[e];
      l[f] = e;  // f <= r: overwrites an entry already read
      spare[t] = e;
      f += 1 - g;
      t += g;
    }
    std::copy(spare, spare + t, l + f);
    return f;
  }

  // Rebuilds the subtree at node x from its examples ex[0, nx) (any order),
  // given ordered per input in `sorted`; `first`, when given, is x's
  // already evaluated split.
  void build_subtree(uint32_t x, const Split* first, const uint32_t* const* sorted, const uint32_t* ex,
                     uint32_t nx) {
    const Node top = nodes_[x];
    // One block per input; a node's lists are the same sub-range of each.
    auto& work = work_.v;
    work.resize(static_cast<size_t>(nx) * p_);
    for (uint32_t j = 0; j < p_; ++j)
      std::copy(sorted[j], sorted[j] + nx, work.begin() + static_cast<size_t>(j) * nx);
    auto& lists = node_lists_.v;
    lists.resize(p_);
    // Index order makes every later sum over a range canonical.
    auto& ord = ord_.v;
    ord.assign(ex, ex + nx);
    std::sort(ord.begin(), ord.end());
    // The fresh subtree in local preorder: a node's false branch is the
    // next one, `right` its true branch.
    auto& fresh = fresh_.v;
    fresh.clear();
    auto& stack = stack_.v;
    stack.clear();
    // `old`: the node at the same position in the subtree being replaced
    // (still in nodes_ until it is freed), whose split is the hint.
    stack.push_back({0, nx, top.depth, top.key, -1, static_cast<int64_t>(x)});
    bool use_first = first != nullptr;
    auto& part = part_.v;
    auto& leaf_lists = leaf_lists_.v;  // fresh leaves' examples, in fresh order
    leaf_lists.clear();
    while (!stack.empty()) {
      const BuildItem it = stack.back();
      stack.pop_back();
      const uint32_t me = static_cast<uint32_t>(fresh.size());
      if (it.parent >= 0) fresh[static_cast<size_t>(it.parent)].right = me;
      Node nd;
      nd.n = it.end - it.begin;
      nd.checked = nd.n;
      nd.depth = it.depth;
      nd.key = it.key;
      nd.dirty = true;
      const uint32_t n = nd.n;
      const size_t rel = it.begin;
      if (!use_first) {
        for (uint32_t j = 0; j < p_; ++j) lists[j] = work.data() + static_cast<size_t>(j) * nx + rel;
        nd.split = evaluate(lists.data(), n, it.depth, it.key, it.old >= 0 ? nodes_[it.old].split : Test{});
      } else {
        nd.split = *first;
      }
      use_first = false;
      if (!nd.split.valid()) nd.split = Test{};
      if (!nd.split.valid()) {
        nd.off = static_cast<uint32_t>(leaf_lists.size());
        nd.cap = n;
        leaf_lists.insert(leaf_lists.end(), ord.data() + it.begin, ord.data() + it.end);
        fresh.push_back(nd);
        continue;
      }
      fresh.push_back(nd);
      // Stable partition: false branch first, both halves stay index-sorted.
      // The test is applied once per example, then read from `goes`.
      const uint8_t* goes = mark(nd.split, ord.data() + it.begin, n, true);
      part.resize(n + 1);  // +1: each loop's last store may be a spare one
      const uint32_t mid = it.begin + stable_partition(ord.data() + it.begin, n, goes, part.data());
      for (uint32_t j = 0; j < p_; ++j)  // the same stable partition per input
        stable_partition(work.data() + static_cast<size_t>(j) * nx + rel, n, goes, part.data());
      const bool had = it.old >= 0 && !nodes_[it.old].leaf();
      const int64_t old_true = had ? static_cast<int64_t>(nodes_[it.old].right) : -1;
      const int64_t old_false = had ? static_cast<int64_t>(nodes_[it.old].left) : -1;
      stack.push_back({mid, it.end, it.depth + 1, child_key(it.key, true), me, old_true});
      stack.push_back({it.begin, mid, it.depth + 1, child_key(it.key, false), -1, old_false});
    }
    // The replaced subtree's nodes below x are freed, its leaves' lists
    // become garbage; the fresh leaves' lists go to the end of the pool.
    auto& gone = gone_.v;
    gone.clear();
    preorder(x, [&](uint32_t j) {
      if (nodes_[j].leaf()) garbage_ += nodes_[j].cap;
      if (j != x) gone.push_back(j);
    }, [](uint32_t) { return false; });
    if (!gone.empty()) {
      for (uint32_t j : gone) {
        nodes_[j] = Node{};
        free_.push_back(j);
      }
      size_t w = 0;  // freed nodes leave the dirty list (their flags are clear now)
      for (uint32_t d : dirty_)
        if (nodes_[d].dirty || d == x) dirty_[w++] = d;
      dirty_.resize(w);
    }
    const uint32_t base = static_cast<uint32_t>(pool_.size());
    pool_.insert(pool_.end(), leaf_lists.begin(), leaf_lists.end());
    // Ids: x for the fresh root, freed or new ones for the rest.
    auto& gid = gid_.v;
    gid.resize(fresh.size());
    gid[0] = x;
    for (size_t r = 1; r < fresh.size(); ++r) {
      if (!free_.empty()) {
        gid[r] = free_.back();
        free_.pop_back();
      } else {
        gid[r] = static_cast<uint32_t>(nodes_.size());
        nodes_.push_back(Node{});
      }
    }
    const bool listed = nodes_[x].dirty;
    rebuilt_.push_back({x, nodes_[x].q, static_cast<uint32_t>(gone.size() + 1)});
    for (size_t r = 0; r < fresh.size(); ++r) {
      Node nd = fresh[r];
      if (nd.leaf()) {
        nd.off += base;
      } else {
        nd.left = gid[r + 1];
        nd.right = gid[nd.right];
      }
      nodes_[gid[r]] = nd;
      if (r > 0 || !listed) dirty_.push_back(gid[r]);
    }
    structure_changed_ = true;
  }

  struct BuildItem {
    uint32_t begin, end, depth;  // examples: ord_[begin, end)
    uint64_t key;
    int64_t parent;  // fresh index whose true branch this is, or -1
    int64_t old;     // id of the replaced node at this position, or -1
  };
  struct QueryItem {
    uint32_t node;
    int64_t parent;  // query index of the parent whose true branch this is, or -1
  };
  std::vector<uint32_t> dirty_;
  std::vector<Rebuilt> rebuilt_;
  bool structure_changed_ = false;
  Scratch<uint32_t> part_, work_, ord_, ord_in_, gathered_, leaf_lists_, lists_block_, pool_next_, gone_, gid_;
  mutable Scratch<uint32_t> walk_;
  Scratch<uint32_t> level_[2];
  Scratch<const uint32_t*> lists_, node_lists_;
  Scratch<uint8_t> mask_, goes_;
  Scratch<Node> fresh_;
  Scratch<BuildItem> stack_;
  Scratch<QueryItem> qstack_;
  Scratch<std::pair<double, uint32_t>> pairs_;
  Scratch<std::vector<uint32_t>> batch_sorted_;
};

}  // namespace txtree
