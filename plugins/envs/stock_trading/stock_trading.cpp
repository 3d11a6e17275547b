// Stock Trading (Strehl et al. 2007; book Section 6.4, Table 6.6 / B.13).
// Facts: docs/domains/stock_trading.md.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace {

class StockTrading : public tx::Env {
 public:
  explicit StockTrading(const tx::Context& ctx)
      : sectors_(ctx.params().get<int32_t>("sectors")),
        stocks_(ctx.params().get<int32_t>("stocks_per_sector")),
        book_actions_(ctx.params().get_string("actions") == "book"),
        stochastic_(ctx.params().get_bool("stochastic")) {
    own_.assign(static_cast<size_t>(sectors_), 0);
    rising_.assign(static_cast<size_t>(sectors_ * stocks_), 0);
    std::vector<double> obs(spec().num_features());
    reset(ctx.seed(), obs.data());
  }

  static tx::Info info() {
    return {
        "stock_trading", "1.0.0",
        "Stock Trading (Strehl et al. 2007; book Section 6.4, Table B.13), a continuing task: "
        "e sectors of o stocks each; state OWN-SEC-i (0/1) then STOCK-i-j (1 = rising). One "
        "step: apply the ownership change; reward +1 per rising and -1 per falling stock of "
        "every owned sector, using the rising bits before the update; then each stock of "
        "sector i rises with probability 0.1 + 0.8 k_i / o, k_i = the number of the sector's "
        "stocks rising at the previous step, drawn independently (deterministic mode: rising = "
        "[probability > 0.5]). Start: every bit uniform. Never terminal. Defaults follow the "
        "book: 3 sectors x 2 stocks (9 features, 512 states) [DISAGREE: the code's runners use "
        "3 stocks per sector] and the book's 6 actions BUY-SEC-i / SELL-SEC-i, BUY setting "
        "OWN = 1 and SELL setting OWN = 0, redundant ones acting as no-ops [CHOICE for the "
        "semantics]; actions: code gives the code's e + 1 actions (TOGGLE-SEC-i flips "
        "ownership, NO-OP does nothing) [DISAGREE]. Reward bounds +-e*o. No seeds. Discount "
        "0.99 (not stated; the code's default).",
        {
            tx::param::int32("sectors", "3", "Number of sectors e.").range(1, 16),
            tx::param::int32("stocks_per_sector", "2",
                               "Stocks per sector o (book 2; the code's runners 3).")
                .range(1, 16),
            tx::param::string("actions", "book",
                              "'book': 2e actions BUY-SEC-1, SELL-SEC-1, ..., (set ownership). "
                              "'code': e + 1 actions TOGGLE-SEC-1..e, NO-OP.")
                .one_of("book|code"),
            tx::param::boolean("stochastic", "true",
                               "Draw the stocks; false = each rises iff its probability > 0.5."),
        }};
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s;
    s.name = "stock_trading";
    for (int i = 1; i <= sectors_; ++i)
      s.features.push_back({"OWN-SEC-" + std::to_string(i), 0, 1, true});
    for (int i = 1; i <= sectors_; ++i)
      for (int j = 1; j <= stocks_; ++j)
        s.features.push_back(
            {"STOCK-" + std::to_string(i) + "-" + std::to_string(j), 0, 1, true});
    if (book_actions_) {
      for (int i = 1; i <= sectors_; ++i) {
        s.actions.push_back("BUY-SEC-" + std::to_string(i));
        s.actions.push_back("SELL-SEC-" + std::to_string(i));
      }
    } else {
      for (int i = 1; i <= sectors_; ++i) s.actions.push_back("TOGGLE-SEC-" + std::to_string(i));
      s.actions.push_back("NO-OP");
    }
    s.reward_min = -double(sectors_ * stocks_);
    s.reward_max = double(sectors_ * stocks_);
    s.discount = 0.99;
    s.episodic = false;
    s.max_steps = 0;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    for (auto& b : own_) b = rng_.bernoulli(0.5) ? 1 : 0;
    for (auto& b : rising_) b = rng_.bernoulli(0.5) ? 1 : 0;
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    // 1. Ownership.
    if (book_actions_) {
      own_[action / 2] = action % 2 == 0 ? 1 : 0;
    } else if (action < static_cast<uint32_t>(sectors_)) {
      own_[action] ^= 1;
    }
    // 2. Reward from the rising bits before this step's update.
    tx::StepResult r;
    for (int i = 0; i < sectors_; ++i) {
      if (!own_[size_t(i)]) continue;
      for (int j = 0; j < stocks_; ++j) r.reward += rising_[size_t(i * stocks_ + j)] ? 1.0 : -1.0;
    }
    // 3. Stocks: a sector's stocks tend to move together.
    for (int i = 0; i < sectors_; ++i) {
      int k = 0;
      for (int j = 0; j < stocks_; ++j) k += rising_[size_t(i * stocks_ + j)];
      const double p = 0.1 + 0.8 * k / stocks_;
      for (int j = 0; j < stocks_; ++j)
        rising_[size_t(i * stocks_ + j)] = (stochastic_ ? rng_.bernoulli(p) : p > 0.5) ? 1 : 0;
    }
    write(observation);
    return r;
  }

 private:
  void write(double* o) const {
    size_t n = 0;
    for (auto b : own_) o[n++] = b;
    for (auto b : rising_) o[n++] = b;
  }

  int sectors_, stocks_;
  bool book_actions_, stochastic_;
  std::vector<uint8_t> own_, rising_;
  tx::Rng rng_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(StockTrading)
