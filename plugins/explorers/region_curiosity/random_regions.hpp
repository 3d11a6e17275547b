// A random partition of the state space into regions, drawn once: the
// regions the book's Competence Progress and Prediction Error comparisons
// (Sec. 6.2.2, after R-IAC, Baranes and Oudeyer 2009) keep their error
// curves in. R-IAC splits its regions by cuts along one dimension at a time;
// here the cuts are random: `count - 1` times a region drawn uniformly is cut
// along a feature drawn uniformly among those it still spans, at a point
// drawn uniformly across its span (between two whole values for an integer
// feature). The result is a binary tree whose leaves are the regions.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace region_curiosity {

class RandomRegions {
 public:
  // Throws tx::InvalidArgument naming the feature when one has no finite
  // bounds to cut within.
  RandomRegions(const std::vector<tx::Feature>& features, uint32_t count, tx::Rng& rng) {
    Box whole;
    for (const auto& f : features) {
      if (!std::isfinite(f.min) || !std::isfinite(f.max))
        throw tx::InvalidArgument("feature '" + f.name + "' has no finite bounds to draw regions within");
      whole.lo.push_back(f.min);
      whole.hi.push_back(f.max);
    }
    nodes_.push_back(Node{});
    boxes_.push_back(std::move(whole));
    uint32_t leaves = 1;
    std::vector<uint32_t> open = {0};  // leaves that can still be cut
    while (leaves < count && !open.empty()) {
      const uint32_t pick = rng.index(static_cast<uint32_t>(open.size()));
      const uint32_t node = open[pick];
      std::vector<uint32_t> spanned;
      for (uint32_t i = 0; i < features.size(); ++i)
        if (cuttable(features[i], boxes_[node], i)) spanned.push_back(i);
      if (spanned.empty()) {
        open.erase(open.begin() + pick);
        continue;
      }
      const uint32_t f = spanned[rng.index(static_cast<uint32_t>(spanned.size()))];
      const Box& box = boxes_[node];
      double cut;
      if (features[f].is_integer) {
        const auto lo = static_cast<int64_t>(std::ceil(box.lo[f]));
        const auto hi = static_cast<int64_t>(std::floor(box.hi[f]));
        cut = static_cast<double>(rng.uniform_int(lo, hi - 1)) + 0.5;
      } else {
        cut = rng.uniform(box.lo[f], box.hi[f]);
      }
      Box below = box, above = box;
      below.hi[f] = cut;
      above.lo[f] = cut;
      const auto below_id = static_cast<uint32_t>(nodes_.size());
      nodes_.push_back(Node{});
      boxes_.push_back(std::move(below));
      nodes_.push_back(Node{});
      boxes_.push_back(std::move(above));
      Node& n = nodes_[node];
      n.feature = static_cast<int32_t>(f);
      n.cut = cut;
      n.below = below_id;
      n.above = below_id + 1;
      open[pick] = below_id;
      open.push_back(below_id + 1);
      ++leaves;
    }
    // Number the leaves in the order they were made.
    for (uint32_t i = 0; i < nodes_.size(); ++i)
      if (nodes_[i].feature < 0) {
        nodes_[i].region = static_cast<uint32_t>(leaves_.size());
        leaves_.push_back(i);
      }
  }

  uint32_t size() const { return static_cast<uint32_t>(leaves_.size()); }

  // The region of a state (values outside the bounds fall in the nearest).
  uint32_t of(const double* state) const {
    uint32_t i = 0;
    while (nodes_[i].feature >= 0) i = state[nodes_[i].feature] < nodes_[i].cut ? nodes_[i].below : nodes_[i].above;
    return nodes_[i].region;
  }

  // A region's bounds on feature f, for tests and descriptions.
  double low(uint32_t region, uint32_t f) const { return boxes_[leaves_[region]].lo[f]; }
  double high(uint32_t region, uint32_t f) const { return boxes_[leaves_[region]].hi[f]; }

 private:
  struct Box {
    std::vector<double> lo, hi;
  };
  struct Node {
    int32_t feature = -1;  // -1: a leaf
    double cut = 0;
    uint32_t below = 0, above = 0, region = 0;
  };
  static bool cuttable(const tx::Feature& f, const Box& b, uint32_t i) {
    if (f.is_integer) return std::floor(b.hi[i]) - std::ceil(b.lo[i]) >= 1;
    return b.hi[i] > b.lo[i];
  }

  std::vector<Node> nodes_;
  std::vector<Box> boxes_;
  std::vector<uint32_t> leaves_;  // node index of each region
};

}  // namespace region_curiosity
