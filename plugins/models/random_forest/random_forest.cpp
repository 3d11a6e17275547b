// TEXPLORE's random forest (book Alg. 4.3 / A.4, §4.2): m member learners,
// each trained on every example with probability w and splitting on random
// input subsets (f). predict() is the aggregate model of Eq. 16, sample()
// asks one member chosen at random (Alg. A.4 line 14).
#include <algorithm>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

// Per-thread buffers for queries. A stack, so that a forest whose members
// are forests (same library, same thread_local) does not reuse a buffer an
// outer call is still filling.
class BufferStack {
 public:
  std::vector<tx_outcome>& acquire() {
    if (depth_ == buffers_.size()) buffers_.emplace_back();
    return buffers_[depth_++];
  }
  void release() { --depth_; }

 private:
  std::deque<std::vector<tx_outcome>> buffers_;  // growth keeps references valid
  size_t depth_ = 0;
};

thread_local BufferStack t_buffers;

struct Lease {
  std::vector<tx_outcome>& v;
  Lease() : v(t_buffers.acquire()) { v.clear(); }
  ~Lease() { t_buffers.release(); }
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;
};

std::string yaml_real(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

class RandomForest final : public tx::Learner {
 public:
  static tx::Info info() {
    tx::Info i;
    i.name = "random_forest";
    i.version = "1.0.0";
    i.description =
        "TEXPLORE's random forest (book Alg. 4.3 / A.4, §4.2). Holds `trees` member learners "
        "(c45_tree by default, m5_tree for Continuous TEXPLORE, or any learner plugin) created "
        "through the host; each example goes to each member with probability sample_prob (w), "
        "and each member drops each input from a split's candidates with probability "
        "feature_drop (f), passed to it as the override feature_drop=f (so the member must "
        "accept that parameter; the override wins over a feature_drop in the member's own "
        "params). predict() returns the aggregate model of Eq. 16, the average of the members' "
        "distributions; sample() draws from one member chosen uniformly (Alg. A.4 line 14); "
        "num_members() and predict_member() expose the members for the variance and KL "
        "disagreement of §6.2 (Eq. 19). Departures: the average and the random choice skip "
        "members that cannot predict yet (no example reached them), so a forest predicts as soon "
        "as one member can [CHOICE]; w defaults to the book's 0.6 (§5.1.1; §5.5 and the code use "
        "0.55). Member i is seeded with derive_seed(seed, i + 1); the example routing uses its "
        "own stream of the forest's seed, copied with the forest.";
    i.params = {
        tx::param::uint32("trees", "5",
                           "Number of members m (book §5.1.1: 5; code 5). Count.")
            .at_least(1),
        tx::param::real("sample_prob", "0.6",
                        "Probability w that each training example is given to each member (Alg. "
                        "A.4 line 8). Book §5.1.1: 0.6; §5.5 and the code: 0.55. Unitless "
                        "probability.")
            .range(0, 1),
        tx::param::real("feature_drop", "0.2",
                        "Probability f that a member drops each input from a split's candidates "
                        "(§4.2; book and code 0.2). Passed to every member as feature_drop=f. "
                        "Unitless probability.")
            .range(0, 1),
        tx::param::node("tree", "c45_tree",
                        "The member learner: a plugin name (c45_tree, m5_tree, ...) or a map "
                        "{name: m5_tree, params: {...}} with the member's own parameters."),
    };
    return i;
  }

  explicit RandomForest(const tx::Context& ctx)
      : num_inputs_(ctx.num_inputs()), rng_(ctx.seed(), 0x666f72657374ull) {
    const tx::Params& p = ctx.params();
    const uint32_t m = p.get<uint32_t>("trees");
    sample_prob_ = p.get_real("sample_prob");
    const double f = p.get_real("feature_drop");
    const std::vector<std::string> overrides = {"feature_drop=" + yaml_real(f)};
    require_feature_drop(ctx);
    members_.reserve(m);
    for (uint32_t i = 0; i < m; ++i)
      members_.push_back(ctx.create_learner("tree", ctx.inputs(), tx::derive_seed(ctx.seed(), i + 1),
                                            overrides));
  }

  void update(const double* inputs, const double* outputs, uint32_t count) override {
    if (count == 0) return;
    if (outputs == nullptr || (num_inputs_ > 0 && inputs == nullptr))
      throw tx::InvalidArgument("update: null input or output array");
    const size_t m = members_.size();
    std::vector<std::vector<double>> xs(m), ys(m);
    // Alg. A.4 lines 7-9: example by example, member by member.
    for (uint32_t e = 0; e < count; ++e) {
      const double* x = inputs + static_cast<size_t>(e) * num_inputs_;
      for (size_t i = 0; i < m; ++i) {
        if (!rng_.bernoulli(sample_prob_)) continue;
        xs[i].insert(xs[i].end(), x, x + num_inputs_);
        ys[i].push_back(outputs[e]);
      }
    }
    for (size_t i = 0; i < m; ++i)
      if (!ys[i].empty())
        tx::LearnerRef(members_[i]).update(xs[i].data(), ys[i].data(),
                                           static_cast<uint32_t>(ys[i].size()));
  }

  // Eq. 16: the members' distributions averaged, equal values merged.
  void predict(const double* input, std::vector<tx_outcome>& out) const override {
    Lease all, one;
    uint32_t answered = 0;
    for (const auto& mem : members_) {
      tx::LearnerRef(mem).predict(input, one.v);
      if (one.v.empty()) continue;
      ++answered;
      all.v.insert(all.v.end(), one.v.begin(), one.v.end());
    }
    out.clear();
    if (answered == 0) return;
    std::sort(all.v.begin(), all.v.end(),
              [](const tx_outcome& a, const tx_outcome& b) { return a.value < b.value; });
    const double scale = 1.0 / answered;
    for (const auto& o : all.v) {
      if (!out.empty() && out.back().value == o.value) out.back().probability += o.probability * scale;
      else out.push_back({o.value, o.probability * scale});
    }
  }

  // Alg. A.4 lines 14-15; a member without a prediction passes to the next.
  bool sample(const double* input, tx::Rng& rng, double& out) const override {
    const uint32_t m = static_cast<uint32_t>(members_.size());
    const uint32_t first = rng.index(m);
    for (uint32_t k = 0; k < m; ++k) {
      const uint32_t i = first + k < m ? first + k : first + k - m;
      if (tx::LearnerRef(members_[i]).sample(input, rng, out)) return true;
    }
    return false;
  }

  uint32_t num_members() const override { return static_cast<uint32_t>(members_.size()); }

  void predict_member(uint32_t member, const double* input,
                      std::vector<tx_outcome>& out) const override {
    if (member >= members_.size())
      throw tx::InvalidArgument("member index " + std::to_string(member) +
                                " is out of range: the forest has " +
                                std::to_string(members_.size()) + " members");
    Lease one;
    tx::LearnerRef(members_[member]).predict(input, one.v);
    out.assign(one.v.begin(), one.v.end());
  }

 private:
  // Every member is created with feature_drop=f: refuse, naming the key, a
  // member plugin that declares it does not take it (1.0 plugins declare no
  // features; their schema then refuses the override).
  static void require_feature_drop(const tx::Context& ctx) {
    const tx_param_node* n = ctx.params().node("tree");
    const tx_params_api* api = ctx.host().params_api();
    const std::string name = n && api->type(n) != TX_NODE_NULL ? tx::parse_plugin_choice(api, n).name
                                                                : ctx.params().get_string("tree");
    tx::FactoryView member;
    if (!ctx.host().find_plugin(name, member) || !member.declares_features) return;
    if (!member.has(TX_FEATURE_LEARNER_FEATURE_DROP))
      ctx.params().fail("tree", "learner '" + name + "' does not accept feature_drop (it does not declare " +
                                    TX_FEATURE_LEARNER_FEATURE_DROP +
                                    "), which random_forest passes to every member");
  }

  uint32_t num_inputs_;
  double sample_prob_ = 0.6;
  tx::Rng rng_;                     // example routing (Alg. A.4 line 8)
  std::vector<tx::Object> members_; // copied deeply through the host
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(RandomForest)
