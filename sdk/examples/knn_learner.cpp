// knn_learner: a k-nearest-neighbour regressor written as a third-party
// texplore learner plugin. It predicts the output of an input as the
// distribution of the outputs of its k nearest stored examples, so it can
// stand in for a tree anywhere a learner is named in YAML: as every learner
// of texplore_model, or as a member of random_forest (it accepts the
// forest's feature_drop).
//
// Design decisions a third party has to make, and the ones made here:
//  - distance: L1 over the inputs, each divided by its range (Feature max -
//    min), so every input weighs the same whatever its unit; an input with no
//    usable range (max <= min, or infinite) counts unscaled;
//  - integer inputs: `integer_inputs: ordinal` (default) scales them like
//    continuous ones, since grid coordinates, levels and counts are ordered;
//    `categorical` compares them exactly (a mismatch costs 1, a whole range),
//    which suits inputs that are labels (texplore_model's action inputs);
//  - ties at the k-th distance: all tied examples share the weight left
//    after the strictly closer ones, so the answer does not depend on the
//    order the examples arrived in and the neighbours always weigh exactly k;
//  - bounded memory: `max_examples`, then `eviction: oldest` (a ring: the
//    newest max_examples are kept) or `random` (reservoir sampling: a
//    uniform sample of everything seen, from the learner's own seeded
//    stream);
//  - feature_drop f: each input is left out of the distance with
//    probability f, drawn once from the seed (a random subspace per learner,
//    the kNN analogue of a tree dropping split candidates), at least one
//    input always stays.
//
// This file includes only the SDK header and the plugin's own extension
// header; it is built out of tree with find_package(TexploreSDK) +
// texplore_add_plugin (see CMakeLists.txt).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "knn_inspect.h"
#include "texplore/sdk.hpp"

namespace {

// Sub-streams of the learner's seed: which inputs feature_drop keeps, and
// the reservoir's replacement draws.
constexpr uint64_t kDropStream = 1;
constexpr uint64_t kReservoirStream = 2;

class KnnLearner final : public tx::Learner {
 public:
  static tx::Info info() {
    return tx::Info(
               "knn_learner", "1.0.0",
               "k-nearest-neighbour regressor (not from the TEXPLORE book; the SDK's worked example of "
               "a third-party learner, docs/plugin-guide.md). Stores up to max_examples training "
               "examples and predicts, for an input, the distribution of the outputs of its k "
               "nearest stored examples: each of them weighs 1/k, equal output values are merged, so "
               "a prediction is a list of (value, probability) pairs summing to 1, and nothing "
               "before the first example. Distance: L1 over the inputs, each divided by its range "
               "(max - min of the input's bounds; unscaled when the range is not positive and "
               "finite). Integer inputs are scaled like the others (integer_inputs: ordinal) or "
               "compared exactly, a mismatch costing 1 (categorical). Examples tied at the k-th "
               "distance share the weight the strictly closer ones leave, so the answer does not "
               "depend on arrival order. sample() draws one neighbour with these weights from the "
               "caller's stream (one uniform per draw). When the memory is full, eviction: oldest "
               "replaces the oldest example (the newest max_examples are kept); random keeps a "
               "uniform sample of all examples seen (reservoir sampling, Vitter's Algorithm R, on "
               "a stream of the learner's seed). feature_drop f (random_forest passes its own): "
               "each input is left out of the distance with probability f, drawn once from the "
               "seed, so each forest member sees a fixed random subset of the inputs; if every "
               "input was dropped one chosen uniformly stays. Costs: a query is O(stored examples x "
               "inputs); a copy (RTMBA copies the model for every update) copies the whole memory.",
               {
                   tx::param::uint32("k", "5",
                                     "Number of neighbours a prediction is made of (count). At most "
                                     "max_examples.")
                       .range(1, 100000),
                   tx::param::uint32("max_examples", "5000",
                                     "Examples kept in memory; further ones evict according to "
                                     "'eviction' (count).")
                       .range(1, 10000000),
                   tx::param::string("eviction", "oldest",
                                     "Which example a new one replaces once the memory is full: "
                                     "oldest (a ring buffer: the newest max_examples stay) or random "
                                     "(reservoir sampling: a uniform sample of every example seen).")
                       .one_of("oldest|random"),
                   tx::param::string("integer_inputs", "ordinal",
                                     "How integer inputs enter the distance: ordinal (divided by "
                                     "their range, like continuous ones) or categorical (0 when "
                                     "equal, 1 otherwise).")
                       .one_of("ordinal|categorical"),
                   tx::param::real("feature_drop", "0",
                                   "Probability f that each input is left out of the distance, drawn "
                                   "once per learner from its seed (random_forest passes its own f). "
                                   "Unitless probability.")
                       .range(0, 1),
               })
        .with_id("com.example.learner.knn_learner");
  }

  explicit KnnLearner(const tx::Context& ctx)
      : k_(ctx.params().get<uint32_t>("k")),
        capacity_(ctx.params().get<uint32_t>("max_examples")),
        evict_random_(ctx.params().get_string("eviction") == "random"),
        num_inputs_(ctx.num_inputs()),
        uses_(draw_inputs(ctx.num_inputs(), ctx.params().get_real("feature_drop"), ctx.seed())),
        reservoir_(ctx.seed(), kReservoirStream) {
    if (k_ > capacity_)
      ctx.params().fail("k", "k = " + std::to_string(k_) + " neighbours cannot be found in a memory of " +
                                 "max_examples = " + std::to_string(capacity_));
    const bool categorical = ctx.params().get_string("integer_inputs") == "categorical";
    for (uint32_t j = 0; j < num_inputs_; ++j) {
      if (!uses_[j]) continue;
      const tx::Feature& f = ctx.inputs()[j];
      const double span = f.max - f.min;
      columns_.push_back({j, categorical && f.is_integer, span > 0 && std::isfinite(span) ? span : 1.0});
    }
  }

  void update(const double* inputs, const double* outputs, uint32_t count) override {
    // Everything is checked first, so a refused batch leaves the memory as it was.
    for (uint32_t e = 0; e < count; ++e) {
      if (!std::isfinite(outputs[e]))
        throw tx::InvalidArgument("update: the output of example " + std::to_string(e) + " is not finite");
      check_finite(inputs + static_cast<size_t>(e) * num_inputs_, "update: example " + std::to_string(e));
    }
    for (uint32_t e = 0; e < count; ++e) store(inputs + static_cast<size_t>(e) * num_inputs_, outputs[e]);
  }

  void predict(const double* input, std::vector<tx_outcome>& out) const override {
    out.clear();
    Search& s = search_buffers();
    const uint32_t k = find_neighbours(input, s);
    if (k == 0) return;
    s.picked.clear();
    for (uint32_t r : s.closer) s.picked.push_back({outputs_[r], false});
    for (uint32_t r : s.tied) s.picked.push_back({outputs_[r], true});
    std::sort(s.picked.begin(), s.picked.end());
    // Counts, not running sums, so the probabilities do not depend on the
    // order the neighbours were found in.
    const double tie_weight = static_cast<double>(k - s.closer.size()) / static_cast<double>(s.tied.size());
    for (size_t i = 0; i < s.picked.size();) {
      const double value = s.picked[i].first;
      uint32_t closer = 0, tied = 0;
      for (; i < s.picked.size() && s.picked[i].first == value; ++i) ++(s.picked[i].second ? tied : closer);
      out.push_back({value, (closer + tied * tie_weight) / k});
    }
  }

  // One neighbour drawn with predict()'s weights, without building the
  // merged distribution: this is the call texplore_model makes per learner
  // and simulated step.
  bool sample(const double* input, tx::Rng& rng, double& out) const override {
    Search& s = search_buffers();
    const uint32_t k = find_neighbours(input, s);
    if (k == 0) return false;
    const double u = rng.uniform() * k;
    const size_t closer = s.closer.size();
    if (u < static_cast<double>(closer)) {
      out = outputs_[s.closer[static_cast<size_t>(u)]];
      return true;
    }
    const double share = (u - static_cast<double>(closer)) / static_cast<double>(k - closer);
    const size_t t = std::min(s.tied.size() - 1, static_cast<size_t>(share * static_cast<double>(s.tied.size())));
    out = outputs_[s.tied[t]];
    return true;
  }

  const void* extension(const char* id) const override {
    if (std::strcmp(id, KNN_INSPECT_EXT) != 0) return nullptr;
    // The functions receive the ABI instance; tx::plugin_of turns it back
    // into this class.
    static const knn_inspect_ext inspect = [] {
      knn_inspect_ext e{};
      e.struct_size = sizeof(e);
      e.stored_examples = [](const void* instance) { return tx::plugin_of<KnnLearner>(instance).stored(); };
      e.examples_seen = [](const void* instance) { return tx::plugin_of<KnnLearner>(instance).seen_; };
      e.uses_input = [](const void* instance, uint32_t index) -> uint8_t {
        const KnnLearner& self = tx::plugin_of<KnnLearner>(instance);
        return index < self.uses_.size() ? self.uses_[index] : 0;
      };
      return e;
    }();
    return &inspect;
  }

 private:
  // An input that enters the distance.
  struct Column {
    uint32_t input;    // index in the learner's input vector
    bool categorical;  // compared exactly
    double span;       // what a difference is divided by
  };

  // Per-thread working memory of a query ([const] calls run concurrently).
  struct Search {
    std::vector<double> query, distance, order;
    std::vector<uint32_t> closer, tied;  // memory rows
    std::vector<std::pair<double, bool>> picked;
  };
  static Search& search_buffers() {
    thread_local Search s;
    return s;
  }

  static std::vector<uint8_t> draw_inputs(uint32_t n, double drop, uint64_t seed) {
    std::vector<uint8_t> keep(n, 1);
    if (drop <= 0.0 || n == 0) return keep;
    tx::Rng rng(seed, kDropStream);
    bool any = false;
    for (auto& k : keep) {
      k = rng.bernoulli(drop) ? 0 : 1;
      any = any || k;
    }
    if (!any) keep[rng.index(n)] = 1;
    return keep;
  }

  uint32_t stored() const { return static_cast<uint32_t>(outputs_.size()); }

  void check_finite(const double* x, const std::string& what) const {
    for (uint32_t j = 0; j < num_inputs_; ++j)
      if (!std::isfinite(x[j])) throw tx::InvalidArgument(what + ": input " + std::to_string(j) + " is not finite");
  }

  // What a memory row holds for input value v of column c.
  static double coordinate(const Column& c, double v) { return c.categorical ? v : v / c.span; }

  void store(const double* x, double y) {
    const uint64_t index = seen_++;
    uint32_t slot = stored();
    const size_t width = columns_.size();
    if (slot < capacity_) {
      rows_.resize(rows_.size() + width);
      outputs_.push_back(y);
    } else if (!evict_random_) {
      slot = oldest_;
      oldest_ = oldest_ + 1 == capacity_ ? 0 : oldest_ + 1;
    } else {
      // Algorithm R: example `index` (0-based) replaces a uniformly chosen
      // slot with probability capacity / (index + 1).
      const uint64_t j = static_cast<uint64_t>(reservoir_.uniform_int(0, static_cast<int64_t>(index)));
      if (j >= capacity_) return;
      slot = static_cast<uint32_t>(j);
    }
    outputs_[slot] = y;
    double* row = rows_.data() + static_cast<size_t>(slot) * width;
    for (size_t c = 0; c < width; ++c) row[c] = coordinate(columns_[c], x[columns_[c].input]);
  }

  // Fills s.closer (rows strictly inside the k-th distance) and s.tied (rows
  // at it); returns k, or 0 while the memory is empty. Then
  // closer < k <= closer + tied.
  uint32_t find_neighbours(const double* input, Search& s) const {
    s.closer.clear();
    s.tied.clear();
    const uint32_t n = stored();
    if (n == 0) return 0;
    check_finite(input, "query");
    const size_t width = columns_.size();
    s.query.resize(width);
    for (size_t c = 0; c < width; ++c) s.query[c] = coordinate(columns_[c], input[columns_[c].input]);
    s.distance.resize(n);
    for (uint32_t r = 0; r < n; ++r) {
      const double* row = rows_.data() + static_cast<size_t>(r) * width;
      double d = 0;
      for (size_t c = 0; c < width; ++c)
        d += columns_[c].categorical ? (row[c] != s.query[c] ? 1.0 : 0.0) : std::fabs(row[c] - s.query[c]);
      s.distance[r] = d;
    }
    const uint32_t k = std::min(k_, n);
    s.order.assign(s.distance.begin(), s.distance.end());
    std::nth_element(s.order.begin(), s.order.begin() + (k - 1), s.order.end());
    const double radius = s.order[k - 1];
    for (uint32_t r = 0; r < n; ++r) {
      if (s.distance[r] < radius) s.closer.push_back(r);
      else if (s.distance[r] == radius) s.tied.push_back(r);
    }
    return k;
  }

  uint32_t k_, capacity_;
  bool evict_random_;
  uint32_t num_inputs_;
  std::vector<uint8_t> uses_;    // per input: 1 = in the distance
  std::vector<Column> columns_;  // the inputs in the distance
  std::vector<double> rows_;     // stored examples, row-major, columns_.size() wide
  std::vector<double> outputs_;
  uint32_t oldest_ = 0;          // eviction: oldest -- the next slot to overwrite
  uint64_t seen_ = 0;            // examples offered to update()
  tx::Rng reservoir_;            // eviction: random -- copied with the learner
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(KnnLearner)
