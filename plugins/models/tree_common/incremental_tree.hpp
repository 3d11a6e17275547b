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
// Storage is flat: examples in one row-major array, node example sets as
// ranges of one permutation array (a node's range is its false branch's
// range followed by its true branch's), nodes in preorder (false branch =
// next node, true branch = `right`). Queries walk a separate compact array
// of 16-byte nodes built after each update; see QNode.
//
// Split search never sorts: each input keeps all examples ordered by
// (value, index); a node's ordered lists are its parent's filtered by the
// parent's test (down the insertion path) or stably partitioned (during a
// rebuild). An update costs O(inputs x examples on the path).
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
//   void finalize();                           rebuild query arrays; may read `dirty`
template <class Derived, class Extra>
class TreeBase {
 public:
  struct Node {
    Test split;              // split.feature < 0: leaf
    uint64_t key = 0;        // path hash; seeds the node's candidate inputs
    uint32_t right = 0;      // true branch (false branch = this index + 1)
    uint32_t end_index = 0;  // one past this subtree's last node
    uint32_t begin = 0, end = 0;  // examples: perm_[begin, end)
    uint32_t depth = 0;
    bool dirty = true;       // examples changed since the last finalize()
    Extra extra{};
    bool leaf() const { return split.feature < 0; }
    uint32_t count() const { return end - begin; }
  };

  TreeBase(uint32_t num_inputs, const Settings& s) : p_(num_inputs), settings_(s) {}

  uint32_t num_inputs() const { return p_; }
  uint32_t num_examples() const { return static_cast<uint32_t>(y_.size()); }
  const double* input(uint32_t k) const { return x_.data() + static_cast<size_t>(k) * p_; }
  double output(uint32_t k) const { return y_[k]; }

  // Adds `count` examples. A batch at least as large as what the tree
  // already holds is built from the root in one pass (cheaper, and by the
  // invariant above the same tree); otherwise each example is inserted.
  void update(const double* in, const double* out, uint32_t count) {
    tx::check_finite_examples(in, out, count, p_);
    if (count == 0) return;
    const uint32_t before = num_examples();
    if (static_cast<uint64_t>(before) + count > std::numeric_limits<uint32_t>::max() / 2)
      throw tx::StateError("update: too many training examples for one tree");
    x_.insert(x_.end(), in, in + static_cast<size_t>(count) * p_);
    y_.insert(y_.end(), out, out + count);
    for (uint32_t k = before; k < before + count; ++k) self().on_add(k);
    sorted_.resize(p_);
    if (count >= before) {
      for (uint32_t j = 0; j < p_; ++j) {
        auto& l = sorted_[j];
        l.resize(num_examples());
        std::iota(l.begin(), l.end(), 0u);
        std::sort(l.begin(), l.end(), [this, j](uint32_t a, uint32_t b) {
          const double xa = input(a)[j], xb = input(b)[j];
          return xa < xb || (xa == xb && a < b);
        });
      }
      rebuild_all();
    } else {
      for (uint32_t k = before; k < before + count; ++k) {
        // k is the largest index: it goes after every equal value.
        for (uint32_t j = 0; j < p_; ++j) {
          auto& l = sorted_[j];
          const double v = input(k)[j];
          l.insert(std::upper_bound(l.begin(), l.end(), v,
                                    [this, j](double a, uint32_t b) { return a < input(b)[j]; }),
                   k);
        }
        insert(k);
      }
    }
    self().finalize();
    for (auto& nd : nodes_) nd.dirty = false;
  }

 protected:
  Derived& self() { return static_cast<Derived&>(*this); }

  // Builds `q` from the build nodes: a node for which `as_leaf(i)` holds is
  // emitted as a leaf with payload `payload(i)` and its subtree is skipped.
  template <class AsLeaf, class Payload>
  void build_query(std::vector<QNode>& q, AsLeaf as_leaf, Payload payload) {
    q.clear();
    if (nodes_.empty()) return;
    auto& stack = qstack_.v;
    stack.clear();
    stack.push_back({0, -1});
    while (!stack.empty()) {
      const QueryItem it = stack.back();
      stack.pop_back();
      const uint32_t me = static_cast<uint32_t>(q.size());
      if (it.parent >= 0) q[static_cast<size_t>(it.parent)].next = me;
      const Node& nd = nodes_[it.node];
      if (nd.leaf() || as_leaf(it.node)) {
        q.push_back({0.0, -1, payload(it.node)});
        continue;
      }
      const int32_t code = nd.split.categorical ? -nd.split.feature - 2 : nd.split.feature;
      q.push_back({nd.split.threshold, code, 0});
      stack.push_back({nd.right, me});
      stack.push_back({it.node + 1, -1});
    }
  }

  uint32_t p_;
  Settings settings_;
  std::vector<double> x_;      // row-major examples
  std::vector<double> y_;
  std::vector<uint32_t> perm_; // example indices, grouped by node
  std::vector<Node> nodes_;    // preorder
  std::vector<std::vector<uint32_t>> sorted_;  // per input: all examples by (value, index)

 private:
  static uint64_t child_key(uint64_t key, bool true_branch) {
    return tx::derive_seed(key, true_branch ? 2 : 1);
  }
  uint64_t root_key() const { return tx::derive_seed(settings_.seed, 0x74726565ull); }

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

  Split evaluate(const uint32_t* const* sorted, uint32_t n, uint32_t depth, uint64_t key, const Test& hint) {
    if (p_ == 0 || n < 2 || n < settings_.min_examples_to_split) return {};
    if (settings_.max_depth > 0 && depth >= settings_.max_depth) return {};
    return self().find(sorted, n, draw_mask(key), hint);
  }

  void rebuild_all() {
    const uint32_t n = num_examples();
    perm_.resize(n);
    std::iota(perm_.begin(), perm_.end(), 0u);
    nodes_.clear();
    Node root;
    root.begin = 0;
    root.end = n;
    root.key = root_key();
    root.end_index = 1;
    nodes_.push_back(root);
    auto& lists = lists_.v;
    lists.resize(p_);
    for (uint32_t j = 0; j < p_; ++j) lists[j] = sorted_[j].data();
    build_subtree(0, nullptr, lists.data());
  }

  // Walks example k down the tree (§4.1): at each node, if the best split
  // of its examples plus k is still its split, k follows it; otherwise the
  // subtree is rebuilt there. At a leaf only its statistics change unless k
  // makes a split worthwhile.
  void insert(uint32_t k) {
    const double* xk = input(k);
    auto& lists = lists_.v;  // the current node's examples plus k, per input
    lists.resize(p_);
    for (uint32_t j = 0; j < p_; ++j) lists[j] = sorted_[j].data();
    uint32_t i = 0, level = 0;
    for (;;) {
      Node& cur = nodes_[i];
      const uint32_t n = cur.count() + 1;
      const Split best = evaluate(lists.data(), n, cur.depth, cur.key, cur.split);
      cur.dirty = true;
      if (!cur.leaf() && best.valid() && same_partition(cur, best, xk)) {
        cur.split.threshold = best.threshold;
        const bool side = cur.split.test(xk);
        const uint32_t child = side ? cur.right : i + 1;
        // The child's ordered lists: this node's, filtered by its test. The
        // test is applied once per example (its range plus k), then read
        // from `goes` for every list.
        const uint32_t m = nodes_[child].count() + 1;
        uint8_t* goes = mark(cur.split, cur.begin, cur.end, side);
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
        i = child;
        continue;
      }
      place(k, i);
      if (cur.leaf() && !best.valid()) return;
      build_subtree(i, &best, lists.data());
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
    const uint32_t old_true = nodes_[nd.right].count();
    return best.n_true - (best.test(xk) ? 1u : 0u) == old_true;
  }

  // Inserts example k at the end of node i's range; i and its ancestors
  // (the nodes whose subtree holds i) grow, later ranges shift.
  void place(uint32_t k, uint32_t i) {
    const uint32_t pos = nodes_[i].end;
    perm_.insert(perm_.begin() + pos, k);
    for (uint32_t j = 0; j < nodes_.size(); ++j) {
      Node& nd = nodes_[j];
      if (j <= i && i < nd.end_index) {
        ++nd.end;
      } else if (nd.begin >= pos) {
        ++nd.begin;
        ++nd.end;
      }
    }
  }

  // goes[e] = (test(e) == side) for the examples in perm_[begin, end); the
  // other entries are stale.
  uint8_t* mark(const Test& t, uint32_t begin, uint32_t end, bool side) {
    auto& g = goes_.v;
    if (g.size() < num_examples()) g.resize(num_examples());
    const uint32_t* ex = perm_.data();
    const double* x = x_.data() + t.feature;
    const size_t p = p_;
    const double v = t.threshold;
    if (t.categorical) {
      for (uint32_t r = begin; r < end; ++r) g[ex[r]] = (x[ex[r] * p] == v) == side;
    } else {
      for (uint32_t r = begin; r < end; ++r) g[ex[r]] = (x[ex[r] * p] > v) == side;
    }
    return g.data();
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

  // Rebuilds the subtree at node x from its examples, given ordered per
  // input in `sorted`; `first`, when given, is x's already evaluated split.
  void build_subtree(uint32_t x, const Split* first, const uint32_t* const* sorted) {
    const Node top = nodes_[x];
    const uint32_t nx = top.count();
    // One block per input; a node's lists are the same sub-range of each.
    auto& work = work_.v;
    work.resize(static_cast<size_t>(nx) * p_);
    for (uint32_t j = 0; j < p_; ++j)
      std::copy(sorted[j], sorted[j] + nx, work.begin() + static_cast<size_t>(j) * nx);
    auto& lists = node_lists_.v;
    lists.resize(p_);
    // Index order makes every later sum over a range canonical.
    std::sort(perm_.begin() + top.begin, perm_.begin() + top.end);
    auto& fresh = fresh_.v;
    fresh.clear();
    auto& stack = stack_.v;
    stack.clear();
    // `old`: the node at the same position in the subtree being replaced
    // (still in nodes_ until splice), whose split is the hint.
    stack.push_back({top.begin, top.end, top.depth, top.key, -1, static_cast<int64_t>(x)});
    bool use_first = first != nullptr;
    auto& part = part_.v;
    while (!stack.empty()) {
      const BuildItem it = stack.back();
      stack.pop_back();
      const uint32_t me = static_cast<uint32_t>(fresh.size());
      if (it.parent >= 0) fresh[static_cast<size_t>(it.parent)].right = me;
      Node nd;
      nd.begin = it.begin;
      nd.end = it.end;
      nd.depth = it.depth;
      nd.key = it.key;
      nd.dirty = true;
      const uint32_t n = it.end - it.begin;
      const size_t rel = it.begin - top.begin;
      if (!use_first) {
        for (uint32_t j = 0; j < p_; ++j) lists[j] = work.data() + static_cast<size_t>(j) * nx + rel;
        nd.split = evaluate(lists.data(), n, it.depth, it.key, it.old >= 0 ? nodes_[it.old].split : Test{});
      } else {
        nd.split = *first;
      }
      use_first = false;
      if (!nd.split.valid()) nd.split = Test{};
      fresh.push_back(nd);
      if (!nd.split.valid()) continue;
      // Stable partition: false branch first, both halves stay index-sorted.
      // The test is applied once per example, then read from `goes`.
      const uint8_t* goes = mark(nd.split, it.begin, it.end, true);
      part.resize(n + 1);  // +1: each loop's last store may be a spare one
      const uint32_t mid = it.begin + stable_partition(perm_.data() + it.begin, n, goes, part.data());
      for (uint32_t j = 0; j < p_; ++j)  // the same stable partition per input
        stable_partition(work.data() + static_cast<size_t>(j) * nx + rel, n, goes, part.data());
      const bool had = it.old >= 0 && !nodes_[it.old].leaf();
      const int64_t old_true = had ? static_cast<int64_t>(nodes_[it.old].right) : -1;
      const int64_t old_false = had ? it.old + 1 : -1;
      stack.push_back({mid, it.end, it.depth + 1, child_key(it.key, true), me, old_true});
      stack.push_back({it.begin, mid, it.depth + 1, child_key(it.key, false), -1, old_false});
    }
    for (size_t r = fresh.size(); r-- > 0;)
      fresh[r].end_index = fresh[r].leaf() ? static_cast<uint32_t>(r + 1) : fresh[fresh[r].right].end_index;
    splice(x, fresh);
  }

  void splice(uint32_t x, std::vector<Node>& fresh) {
    const uint32_t old_end = nodes_[x].end_index;
    const int64_t delta = static_cast<int64_t>(fresh.size()) - static_cast<int64_t>(old_end - x);
    auto shift = [&](uint32_t v) {
      return v >= old_end ? static_cast<uint32_t>(static_cast<int64_t>(v) + delta) : v;
    };
    for (uint32_t j = 0; j < x; ++j) {
      nodes_[j].end_index = shift(nodes_[j].end_index);
      if (!nodes_[j].leaf()) nodes_[j].right = shift(nodes_[j].right);
    }
    for (size_t j = old_end; j < nodes_.size(); ++j) {
      nodes_[j].end_index = shift(nodes_[j].end_index);
      if (!nodes_[j].leaf()) nodes_[j].right = shift(nodes_[j].right);
    }
    for (auto& nd : fresh) {
      nd.end_index += x;
      if (!nd.leaf()) nd.right += x;
    }
    if (fresh.size() == old_end - x) {
      std::copy(fresh.begin(), fresh.end(), nodes_.begin() + x);
    } else {
      nodes_.erase(nodes_.begin() + x, nodes_.begin() + old_end);
      nodes_.insert(nodes_.begin() + x, fresh.begin(), fresh.end());
    }
  }

  struct BuildItem {
    uint32_t begin, end, depth;
    uint64_t key;
    int64_t parent;  // fresh index whose true branch this is, or -1
    int64_t old;     // nodes_ index of the replaced node at this position, or -1
  };
  struct QueryItem {
    uint32_t node;
    int64_t parent;  // query index of the parent whose true branch this is, or -1
  };
  Scratch<uint32_t> part_, work_;
  Scratch<uint32_t> level_[2];
  Scratch<const uint32_t*> lists_, node_lists_;
  Scratch<uint8_t> mask_, goes_;
  Scratch<Node> fresh_;
  Scratch<BuildItem> stack_;
  Scratch<QueryItem> qstack_;
};

}  // namespace txtree
