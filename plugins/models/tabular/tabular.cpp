// A table as a learner: one empirical distribution of the output per cell of
// the discretised input. The tabular row of the book's model comparison
// (Section 5.2.1, Figs. 5.7-5.8) composes from it as every other row does,
// as the per-feature learner of texplore_model.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

using Cell = std::vector<uint32_t>;

struct CellHash {
  size_t operator()(const Cell& c) const noexcept {
    uint64_t h = 0x9E3779B97F4A7C15ull ^ c.size();
    for (uint32_t v : c) {
      uint64_t x = h + v;
      h = tx::splitmix64(x);
    }
    return static_cast<size_t>(h);
  }
};

// The outputs seen in one cell, with their counts.
struct Counts {
  std::map<double, uint64_t> of_value;
  uint64_t total = 0;
};

class Tabular final : public tx::Learner {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "tabular";
    i.version = "1.0.0";
    i.description =
        "A table as a learner: the inputs are discretised as tabular_model discretises states "
        "(DISCRETIZE of book Algs. 3.2/A.1: an integer input with at most nbins values keeps one "
        "cell per value, any other input is cut into nbins equal-width bins of the range the host "
        "gives for it, values outside it going to the end bins), and each cell predicts the "
        "empirical distribution of the outputs of the examples that fell into it, over their "
        "exact values (as c45_tree's leaves do). A cell no example reached has no prediction: "
        "texplore_model then reports the state-action unknown, which its planner treats as the "
        "end of a rollout. No generalisation between cells, so it needs every cell visited: the "
        "tabular row of the model comparison of the book's Section 5.2.1 (Figs. 5.7-5.8). Needs "
        "the inputs' ranges from the host (every 1.1 host gives them).";
    i.params = {
        tx::param::int_list("nbins", "[10]",
                            "Cells per input: one value for every input or one per input. Integer "
                            "inputs with at most that many values keep one cell per value; 0 = one "
                            "cell per integer value (integer inputs only). Count of cells.")
            .at_least(0),
    };
    return i;
  }

  explicit Tabular(const tx::Context& ctx) : inputs_(ctx.num_inputs()) {
    try {
      disc_ = tx::Discretizer(ctx.inputs(), ctx.params().get_int_list("nbins"));
    } catch (const tx::InvalidArgument& e) {
      ctx.params().fail("nbins", e.what());
    }
  }

  std::unique_ptr<tx::Learner> clone() const override { return std::make_unique<Tabular>(*this); }

  void update(const double* inputs, const double* outputs, uint32_t count) override {
    tx::check_finite_examples(inputs, outputs, count, inputs_);
    Cell key;
    for (uint32_t e = 0; e < count; ++e) {
      cell_of(inputs + static_cast<size_t>(e) * inputs_, key);
      Counts& c = table_[key];
      ++c.of_value[outputs[e]];
      ++c.total;
    }
  }

  void predict(const double* input, std::vector<tx_outcome>& out) const override {
    out.clear();
    thread_local Cell key;
    cell_of(input, key);
    const auto it = table_.find(key);
    if (it == table_.end()) return;
    const double n = static_cast<double>(it->second.total);
    for (const auto& [value, count] : it->second.of_value) out.push_back({value, static_cast<double>(count) / n});
  }

 private:
  void cell_of(const double* x, Cell& key) const {
    key.resize(inputs_);
    for (uint32_t j = 0; j < inputs_; ++j) key[j] = disc_.cell(j, x[j]);
  }

  uint32_t inputs_;
  tx::Discretizer disc_;
  std::unordered_map<Cell, Counts, CellHash> table_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Tabular)
