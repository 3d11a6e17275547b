// DECORATE (Melville and Mooney 2003; the book's Section 8.4.2 proposes it
// for TEXPLORE's model): an ensemble grown one member at a time, each
// candidate trained on the real examples plus artificial ones labelled
// against the committee's current opinion, and kept only if the committee's
// error on the real examples does not rise. Diversity is built in, where a
// random forest gets it from bagging and dropped inputs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class Decorate final : public tx::Learner {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "decorate";
    i.version = "1.0.0";
    i.description =
        "DECORATE (Melville and Mooney 2003), the diverse ensemble the book's Section 8.4.2 "
        "proposes for TEXPLORE's model. Built from the real examples R: the first member learns "
        "R; then, until the committee has `members` members or max_iterations candidates were "
        "tried, artificial_ratio * |R| artificial inputs are drawn (each input independently: an "
        "integer input from its empirical distribution in R, any other from a Gaussian with its "
        "mean and standard deviation in R, clipped to its range) and labelled against the "
        "committee, a candidate member learns R plus them, and it stays if the committee's error "
        "on R does not rise. Labels: when R has at most max_classes distinct outputs, a class "
        "drawn with probability proportional to 1 / P_committee(class) (the paper's rule; "
        "P floored at 0.001); otherwise (regression, beyond the paper) the committee's mean plus "
        "or minus (at random) twice the larger of its members' spread and a tenth of R's output "
        "spread [CHOICE]. The error is the share of R whose most likely committee value is "
        "wrong, or with regression the mean |committee mean - output|, which may rise by "
        "regression_tolerance * sd(outputs) per member. Incremental [CHOICE]: "
        "new examples go to every member at once, and the committee is rebuilt from all of R "
        "whenever R has grown by the factor rebuild_growth since the last build, so the cost of "
        "building stays a constant factor of one member learning R. predict() averages the "
        "members' distributions (Eq. 16, as random_forest); num_members() is `members` and "
        "predict_member() answers from the committee's members, repeating them cyclically while "
        "the committee is smaller (a build keeps only the candidates that do not raise its "
        "error), for the variance and disagreement of the book's Section 6.2 [CHOICE]. "
        "Every member is a copy of one member created with the seed's first stream; the "
        "artificial examples come from the learner's own stream, copied with it.";
    i.params = {
        tx::param::uint32("members", "5", "C_size: the committee's largest size. Count.").range(1, 1000),
        tx::param::uint32("max_iterations", "15",
                           "I_max: candidates tried per build, the first member included (the paper: "
                           "50). Count.")
            .range(1, 100000),
        tx::param::real("artificial_ratio", "1",
                        "R_size: artificial examples per candidate, as a multiple of |R| (the paper: "
                        "0.5 to 1). Unitless.")
            .range(0.01, 100),
        tx::param::uint32("max_classes", "32",
                           "Outputs with at most this many distinct values are classes; more make it "
                           "regression. Count.")
            .range(1, 1000000),
        tx::param::real("rebuild_growth", "2",
                        "Rebuild the committee when R has grown by this factor since the last build. "
                        "Unitless, > 1.")
            .at_least(1.01),
        tx::param::real("regression_tolerance", "0.05",
                        "With regression, a candidate stays if the committee's mean absolute error on "
                        "R rises by at most this times the standard deviation of R's outputs (above "
                        "the best error so far) [CHOICE: with a continuous error any new opinion "
                        "raises it]; classes keep the paper's rule (no rise). Unitless.")
            .range(0, 10),
        tx::param::node("member", "c45_tree",
                        "The member learner: a plugin name (c45_tree, m5_tree, ...) or a map {name: "
                        "m5_tree, params: {...}}."),
    };
    return i;
  }

  explicit Decorate(const tx::Context& ctx) : ctx_inputs_(ctx.inputs()), seed_(ctx.seed()), rng_(ctx.seed(), 0xdec0) {
    const tx::Params& p = ctx.params();
    size_ = p.get<uint32_t>("members");
    iterations_ = p.get<uint32_t>("max_iterations");
    ratio_ = p.get_real("artificial_ratio");
    max_classes_ = p.get<uint32_t>("max_classes");
    growth_ = p.get_real("rebuild_growth");
    tolerance_ = p.get_real("regression_tolerance");
    // The context does not outlive the constructor: one untrained member is
    // created now (so a bad member choice is refused here), and every member
    // is a copy of it made through the host.
    prototype_ = ctx.create_learner("member", ctx.inputs(), tx::derive_seed(seed_, 1));
  }

  std::unique_ptr<tx::Learner> clone() const override { return std::make_unique<Decorate>(*this); }

  void update(const double* inputs, const double* outputs, uint32_t count) override {
    const size_t d = ctx_inputs_.size();
    tx::check_finite_examples(inputs, outputs, count, static_cast<uint32_t>(d));
    if (count == 0) return;
    x_.insert(x_.end(), inputs, inputs + static_cast<size_t>(count) * d);
    y_.insert(y_.end(), outputs, outputs + count);
    if (committee_.empty() || static_cast<double>(y_.size()) >= growth_ * static_cast<double>(built_at_)) {
      build();
      return;
    }
    for (auto& m : committee_) tx::LearnerRef(m).update(inputs, outputs, count);
  }

  void predict(const double* input, std::vector<tx_outcome>& out) const override {
    out.clear();
    thread_local std::vector<tx_outcome> one, all;
    all.clear();
    uint32_t answered = 0;
    for (const auto& m : committee_) {
      tx::LearnerRef(m).predict(input, one);
      if (one.empty()) continue;
      ++answered;
      all.insert(all.end(), one.begin(), one.end());
    }
    if (answered == 0) return;
    std::sort(all.begin(), all.end(), [](const tx_outcome& a, const tx_outcome& b) { return a.value < b.value; });
    for (const auto& o : all) {
      if (!out.empty() && out.back().value == o.value) out.back().probability += o.probability / answered;
      else out.push_back({o.value, o.probability / answered});
    }
  }

  // Fixed for the learner's life (models and explorers size their views by
  // it before any data): `members`, the committee's members repeating
  // cyclically while it has fewer.
  uint32_t num_members() const override { return size_; }

  void predict_member(uint32_t member, const double* input, std::vector<tx_outcome>& out) const override {
    if (member >= size_)
      throw tx::InvalidArgument("member index " + std::to_string(member) + " is out of range: the committee has " +
                                std::to_string(size_) + " members");
    out.clear();
    if (committee_.empty()) return;
    tx::LearnerRef(committee_[member % committee_.size()]).predict(input, out);
  }

 private:
  static double mean_of(const std::vector<tx_outcome>& d) {
    double m = 0, w = 0;
    for (const auto& o : d) m += o.value * o.probability, w += o.probability;
    return w > 0 ? m / w : 0.0;
  }

  tx::Object fresh_member() const { return prototype_; }  // an untrained deep copy

  // The committee's error on the real examples.
  double error(bool classes) const {
    const size_t d = ctx_inputs_.size(), n = y_.size();
    std::vector<tx_outcome> p;
    double err = 0;
    for (size_t e = 0; e < n; ++e) {
      predict(&x_[e * d], p);
      if (p.empty()) {
        err += classes ? 1.0 : std::fabs(y_[e]);
        continue;
      }
      if (classes) {
        const auto best = std::max_element(p.begin(), p.end(), [](const tx_outcome& a, const tx_outcome& b) {
          return a.probability < b.probability;
        });
        err += best->value == y_[e] ? 0.0 : 1.0;
      } else {
        err += std::fabs(mean_of(p) - y_[e]);
      }
    }
    return err / static_cast<double>(n);
  }

  // Melville and Mooney's Fig. 1, on all the real examples.
  void build() {
    const size_t d = ctx_inputs_.size(), n = y_.size();
    ++builds_;
    built_at_ = n;
    committee_.clear();
    std::map<double, uint32_t> class_count;
    for (double y : y_) ++class_count[y];
    const bool classes = class_count.size() <= max_classes_;
    double y_mean = 0, y_sd = 0;
    for (double y : y_) y_mean += y;
    y_mean /= static_cast<double>(n);
    for (double y : y_) y_sd += (y - y_mean) * (y - y_mean);
    y_sd = std::sqrt(y_sd / static_cast<double>(n));
    // Each input's distribution in R.
    std::vector<double> mean(d, 0.0), sd(d, 0.0);
    std::vector<std::vector<double>> values(d);
    for (size_t j = 0; j < d; ++j) {
      for (size_t e = 0; e < n; ++e) mean[j] += x_[e * d + j];
      mean[j] /= static_cast<double>(n);
      for (size_t e = 0; e < n; ++e) sd[j] += (x_[e * d + j] - mean[j]) * (x_[e * d + j] - mean[j]);
      sd[j] = std::sqrt(sd[j] / static_cast<double>(n));
      if (ctx_inputs_[j].is_integer)
        for (size_t e = 0; e < n; ++e) values[j].push_back(x_[e * d + j]);
    }
    auto train = [&](tx::Object& m, const std::vector<double>& xs, const std::vector<double>& ys) {
      tx::LearnerRef(m).update(xs.data(), ys.data(), static_cast<uint32_t>(ys.size()));
    };
    tx::Object first = fresh_member();
    train(first, x_, y_);
    committee_.push_back(first);
    double committee_error = error(classes);
    const size_t artificial = std::max<size_t>(1, static_cast<size_t>(std::lround(ratio_ * static_cast<double>(n))));
    std::vector<double> ax, ay, p_class;
    std::vector<tx_outcome> p, member;
    for (uint32_t trial = 1; trial < iterations_ && committee_.size() < size_; ++trial) {
      ax.assign(x_.begin(), x_.end());
      ay.assign(y_.begin(), y_.end());
      std::vector<double> x(d);
      for (size_t a = 0; a < artificial; ++a) {
        for (size_t j = 0; j < d; ++j) {
          const tx::Feature& f = ctx_inputs_[j];
          if (f.is_integer) x[j] = values[j][rng_.index(static_cast<uint32_t>(values[j].size()))];
          else x[j] = rng_.normal(mean[j], sd[j]);
          if (f.max > f.min) x[j] = std::clamp(x[j], f.min, f.max);
        }
        predict(x.data(), p);
        double label = y_mean;
        if (classes) {  // P(class) inverted and normalised
          p_class.clear();
          double total = 0;
          for (const auto& [value, count] : class_count) {
            double q = 0.001;
            for (const auto& o : p)
              if (o.value == value) q = std::max(q, o.probability);
            p_class.push_back(1.0 / q);
            total += 1.0 / q;
          }
          double u = rng_.uniform() * total;
          auto it = class_count.begin();
          for (size_t c = 0; c < p_class.size(); ++c, ++it) {
            label = it->first;
            if (u < p_class[c]) break;
            u -= p_class[c];
          }
        } else {
          const double mu = p.empty() ? y_mean : mean_of(p);
          double spread = 0;
          for (const auto& m : committee_) {
            tx::LearnerRef(m).predict(x.data(), member);
            if (!member.empty()) spread = std::max(spread, std::fabs(mean_of(member) - mu));
          }
          const double delta = 2 * std::max(spread, 0.1 * y_sd);
          label = mu + (rng_.bernoulli(0.5) ? delta : -delta);
        }
        ax.insert(ax.end(), x.begin(), x.end());
        ay.push_back(label);
      }
      tx::Object candidate = fresh_member();
      train(candidate, ax, ay);
      committee_.push_back(candidate);
      const double e = error(classes);
      // A regression committee's error is continuous: any new opinion raises
      // it a little, so a candidate may add regression_tolerance * sd(y).
      if (e <= committee_error + (classes ? 0.0 : tolerance_ * y_sd)) committee_error = std::min(committee_error, e);
      else committee_.pop_back();
    }
  }

  std::vector<tx::Feature> ctx_inputs_;
  uint64_t seed_;
  tx::Rng rng_;
  uint32_t size_ = 5, iterations_ = 15, max_classes_ = 32;
  double ratio_ = 1, growth_ = 2, tolerance_ = 0.05;
  tx::Object prototype_;
  std::vector<double> x_, y_;
  std::vector<tx::Object> committee_;
  size_t built_at_ = 0;
  uint64_t builds_ = 0;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Decorate)
