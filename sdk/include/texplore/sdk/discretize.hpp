// DISCRETIZE(s, nBins, minVals, maxVals) of the book's Algorithms 3.2/A.1,
// for plugins that keep tables over states (tabular models, value iteration,
// UCT's value function). Integer features with few values keep one cell per
// value; others are cut into equal-width bins over [min, max].
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "texplore/sdk/error.hpp"
#include "texplore/sdk/spec.hpp"

namespace tx {

class Discretizer {
 public:
  Discretizer() = default;
  // `bins`: one entry (applies to every feature) or one per feature; 0 means
  // "one cell per integer value" for an integer feature.
  Discretizer(const std::vector<Feature>& features, const std::vector<long long>& bins) {
    if (bins.size() != 1 && bins.size() != features.size())
      throw InvalidArgument("nbins needs 1 or " + std::to_string(features.size()) + " entries, got " +
                            std::to_string(bins.size()));
    for (size_t i = 0; i < features.size(); ++i) {
      const Feature& f = features[i];
      const long long b = bins.size() == 1 ? bins[0] : bins[i];
      Axis ax;
      ax.min = f.min;
      ax.max = f.max;
      const double levels = std::floor(f.max) - std::ceil(f.min) + 1;
      if (f.is_integer && (b == 0 || levels <= static_cast<double>(b))) {
        ax.integer = true;
        ax.min = std::ceil(f.min);
        ax.cells = static_cast<uint32_t>(std::max(1.0, levels));
      } else {
        if (b <= 0) throw InvalidArgument("nbins must be positive for continuous feature '" + f.name + "'");
        ax.cells = static_cast<uint32_t>(b);
        ax.width = (f.max - f.min) / static_cast<double>(b);
        if (!(ax.width > 0)) ax.width = 1;
      }
      axes_.push_back(ax);
    }
  }

  size_t num_features() const { return axes_.size(); }
  uint32_t cells(size_t feature) const { return axes_[feature].cells; }

  uint32_t cell(size_t feature, double x) const {
    const Axis& ax = axes_[feature];
    double c = ax.integer ? std::round(x) - ax.min : std::floor((x - ax.min) / ax.width);
    if (!(c >= 0)) c = 0;  // also catches NaN
    if (c > ax.cells - 1) c = ax.cells - 1;
    return static_cast<uint32_t>(c);
  }
  // The representative value of a cell (its integer value or its centre).
  double value(size_t feature, uint32_t cell) const {
    const Axis& ax = axes_[feature];
    return ax.integer ? ax.min + cell : ax.min + (cell + 0.5) * ax.width;
  }
  // Row-major index over all features; fits 64 bits for any practical grid.
  uint64_t index(const double* s) const {
    uint64_t idx = 0;
    for (size_t i = 0; i < axes_.size(); ++i) idx = idx * axes_[i].cells + cell(i, s[i]);
    return idx;
  }
  // Number of distinct indices (saturates at UINT64_MAX).
  uint64_t size() const {
    uint64_t n = 1;
    for (const auto& ax : axes_) {
      if (n > UINT64_MAX / ax.cells) return UINT64_MAX;
      n *= ax.cells;
    }
    return n;
  }
  // The representative state of an index.
  void state(uint64_t idx, double* s) const {
    for (size_t i = axes_.size(); i-- > 0;) {
      s[i] = value(i, static_cast<uint32_t>(idx % axes_[i].cells));
      idx /= axes_[i].cells;
    }
  }

 private:
  struct Axis {
    bool integer = false;
    double min = 0, max = 0, width = 1;
    uint32_t cells = 1;
  };
  std::vector<Axis> axes_;
};

// One 64-bit key per discretized state, k-action history and action, for
// tables over state-history-actions (tabular models). A history slot holds
// its action + 1, or 0 where the history is shorter than k.
class StateActionKeys {
 public:
  StateActionKeys() = default;
  StateActionKeys(const Discretizer& disc, uint32_t num_actions, uint32_t history_length)
      : disc_(disc), na_(num_actions), k_(history_length) {}
  // False when cells x histories x actions exceed 2^64 (keys would merge).
  bool fit() const {
    uint64_t keys = disc_.size();
    for (uint32_t i = 0; i <= k_ && keys != UINT64_MAX; ++i) {
      const uint64_t factor = i < k_ ? na_ + 1 : na_;
      keys = keys > UINT64_MAX / factor ? UINT64_MAX : keys * factor;
    }
    return keys != UINT64_MAX;
  }
  uint64_t key(const double* s, const uint32_t* h, uint32_t hl, uint32_t a) const {
    uint64_t k = disc_.index(s);
    for (uint32_t i = 0; i < k_; ++i) k = k * (na_ + 1) + (i < hl ? h[i] + 1 : 0);
    return k * na_ + a;
  }
  const Discretizer& discretizer() const { return disc_; }

 private:
  Discretizer disc_;
  uint64_t na_ = 1;
  uint32_t k_ = 0;
};

}  // namespace tx
