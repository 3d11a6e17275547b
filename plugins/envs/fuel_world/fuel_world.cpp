// Fuel World (book Section 5.1.2, Tables 5.1/5.2/B.2, Section 6.3.2;
// docs/domains/fuel_world.md).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "../common/seed_experience.hpp"
#include "texplore/sdk.hpp"

namespace {

constexpr int kMaxRow = 20, kMaxCol = 30;
constexpr int kBookGoalRow = 11, kBookGoalCol = 24;
constexpr double kDeathReward = -400;

// Internal directions, clockwise from north (the code's action order), so
// the +-45 degree slips are the index neighbours mod 8. NORTH = ROW + 1.
constexpr int kDRow[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDCol[8] = {0, 1, 1, 1, 0, -1, -1, -1};
// External action index -> internal direction.
constexpr int kBookOrder[8] = {0, 2, 4, 6, 1, 3, 5, 7};  // N, E, S, W, NE, SE, SW, NW
constexpr int kCodeOrder[8] = {0, 1, 2, 3, 4, 5, 6, 7};  // N, NE, E, SE, S, SW, W, NW
const char* const kDirNames[8] = {"NORTH", "NORTHEAST", "EAST", "SOUTHEAST",
                                  "SOUTH", "SOUTHWEST", "WEST", "NORTHWEST"};

struct Cell {
  int row = 0, col = 0, fuel = 0;
};

class FuelWorld : public tx::Env {
 public:
  explicit FuelWorld(const tx::Context& ctx)
      : high_(ctx.params().get_string("variation") == "high"),
        stochastic_(ctx.params().get_bool("stochastic")),
        order_(ctx.params().get_string("action_order") == "code" ? kCodeOrder : kBookOrder),
        code_tank_(ctx.params().get_string("empty_tank") == "code"),
        add_station_(ctx.params().get_string("station_cost") == "add"),
        seeds_(ctx.params().get_string("seeds")),
        seed_(ctx.seed()),
        clock_(tx::read_max_steps(ctx.params())) {
    const tx::Params& p = ctx.params();
    read_world(p);
    const auto s = tx::read_int_start(p, 3, "expected [ROW, COL, FUEL] or [] for the random start");
    if (!s.empty()) {
      if (s[0] < 0 || s[0] > kMaxRow || s[1] < 0 || s[1] > kMaxCol)
        p.fail("start", "ROW must lie in 0..20 and COL in 0..30");
      if (s[0] == goal_row_ && s[1] == goal_col_)
        p.fail("start", "the start may not be the goal (" + std::to_string(goal_row_) + ", " +
                            std::to_string(goal_col_) + ")");
      const long long min_fuel = code_tank_ ? 0 : 1;
      if (s[2] < min_fuel || s[2] > max_fuel_)
        p.fail("start", "FUEL must lie in " + std::to_string(min_fuel) + ".." + std::to_string(max_fuel_) +
                            " (below is the out-of-fuel terminal state)");
      fixed_start_ = true;
      start_ = {static_cast<int>(s[0]), static_cast<int>(s[1]), static_cast<int>(s[2])};
    }
    double obs[3];
    reset(ctx.seed(), obs);
  }

  static tx::Info info() {
    return {
        "fuel_world", "1.0.0",
        "Fuel World of the book's Section 5.1.2 (Tables 5.1/5.2/B.2; "
        "docs/domains/fuel_world.md): a 21 x 31 "
        "grid without interior walls (ROW 0..20, COL 0..30, NORTH = ROW+1) and a FUEL level "
        "(0..60), all integer. Start ROW ~ U{7..12}, COL ~ U{0..4}, FUEL ~ U{14..18}; goal "
        "(11,24) terminal. Each step: FUEL - 1; acting from a fuel-station row (ROW 0 or 20) "
        "adds 20 (capped at 60); the executed direction is the chosen one with probability 0.8, "
        "else one of its two 45-degree neighbours, 0.1 each; reward from the pre-move cell: "
        "-400 when out of fuel, else the station cost R(x) = base - (x mod 5) a when acting "
        "from a station row (ROW 20: base -18, a = 1 (low) or base -10, a = 5 (high); ROW 0: "
        "-21/1 or -13/5: the code's values by ROW index, which equal the book's Table 5.2 "
        "'bottom'/'top'), else -1 for an executed cardinal and -1.4 for an executed diagonal "
        "move; a diagonal blocked on one axis slides along the border. As in the code the "
        "station cost replaces the move cost (`station_cost: add` adds them, a reading of the "
        "book's 'additional cost'). [DISAGREE] Out of fuel: by default the episode ends with "
        "-400 when FUEL reaches 0, as the book says (FUEL bounds [0, 60]); `empty_tank: code` "
        "lets the agent act at 0 and die at -1 (bounds [-1, 60]). [DISAGREE] Action order: the "
        "book's N, E, S, W, NE, SE, SW, NW by default; `action_order: code` gives the code's "
        "clockwise N, NE, E, SE, S, SW, W, NW. [DISAGREE] Reward bounds [-400, 0] as the code "
        "reports them; the book's '+20' is the refuel amount, no reward is positive. Seeds: the "
        "book's 8 (two each: at the goal, acting from ROW 0, acting from ROW 20, running out "
        "of fuel), made by running the code's 4-seed block twice; `seeds: code` gives its 4. "
        "They go through the env's own step, with its noise, drawn from a stream of the "
        "object's seed, as in the code. `stochastic: false` is the deterministic variant of "
        "the book's heat maps (Figs 5.5/5.6). Discount 0.99 and the 1000-step cap are the "
        "code's (the book states neither); 10 Hz as in the book's runs.",
        {tx::param::string("variation", "low",
                           "Station cost variation (Table 5.2): low = ROW 20 base -18, a = 1 and "
                           "ROW 0 base -21, a = 1; high = ROW 20 base -10, a = 5 and ROW 0 base "
                           "-13, a = 5.")
             .one_of("low|high"),
         tx::param::boolean("stochastic", "true",
                            "Action noise: 0.8 the chosen direction, 0.1 each 45-degree "
                            "neighbour (book and code). false = deterministic moves, the "
                            "variant of the book's heat maps."),
         tx::param::string("action_order", "book",
                           "book: 0..7 = NORTH, EAST, SOUTH, WEST, NORTHEAST, SOUTHEAST, "
                           "SOUTHWEST, NORTHWEST (Table 5.1); code: NORTH, NORTHEAST, EAST, "
                           "SOUTHEAST, SOUTH, SOUTHWEST, WEST, NORTHWEST.")
             .one_of("book|code"),
         tx::param::string("empty_tank", "book",
                           "book: the step on which FUEL reaches 0 pays -400 and ends the "
                           "episode; code: the agent may act at FUEL 0 and the step reaching -1 "
                           "pays -400 and ends it.")
             .one_of("book|code"),
         tx::param::string("station_cost", "replace",
                           "replace: acting from a station row pays R(x) instead of the move "
                           "cost (the code); add: R(x) plus the move cost.")
             .one_of("replace|add"),
         tx::param::string("seeds", "book",
                           "book: 8 seeds (the code's 4 drawn twice); code: 4 seeds: at the goal "
                           "(FUEL ~ U{2..40}, random action: r = 0, unchanged, terminal), from "
                           "ROW 0 and from ROW 20 (COL ~ U{1..29}, FUEL ~ U{2..40}, random "
                           "action), and running out of fuel (ROW ~ U{1..19}, COL ~ U{1..22}, "
                           "FUEL at the last level, random action: r = -400, terminal); none.")
             .one_of("book|code|none"),
         tx::max_steps_param("1000",
                                "Episode cap in steps (the code's MAXSTEPS; the book states none); "
                                "reaching it truncates the episode. 0 = no cap."),
         tx::int_start_param("Fixed start [ROW, COL, FUEL] instead of the random start (not the "
                                "goal; FUEL 1..max_fuel, or 0..max_fuel with empty_tank: code); "
                                "default [] = random."),
         tx::param::real_list("station_costs", "[]",
                              "The station costs of Equation 18 as numbers instead of "
                              "`variation`: [ROW 0 base, ROW 20 base, a], so acting from COL x "
                              "of a station row pays base - (x mod 5) a. [] = from variation "
                              "(low: [-21, -18, 1]; high: [-13, -10, 5])."),
         tx::param::int_list("goal", "[]",
                             "The goal cell [ROW, COL] (not on a station row). [] = the book's "
                             "(11, 24)."),
         tx::param::int32("max_fuel", "60",
                          "The tank's capacity: FUEL's upper bound and the refuelling cap (book "
                          "60). At least 18, the random start's highest level.")
             .range(18, 100000),
         tx::param::int32("refuel", "20",
                          "Fuel added by acting from a station row, before the cap (book 20).")
             .range(0, 100000)}};
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_);
    s.features = {{"ROW", 0, kMaxRow, true},
                  {"COL", 0, kMaxCol, true},
                  {"FUEL", code_tank_ ? -1.0 : 0.0, double(max_fuel_), true}};
    for (int a = 0; a < 8; ++a) s.actions.emplace_back(kDirNames[order_[a]]);
    s.reward_min = kDeathReward;
    s.reward_max = 0;
    s.discount = 0.99;  // not stated in the book; the code's default
    s.action_rate_hz = 10;  // Section 5.1.2 ran at 10 Hz
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    if (fixed_start_) {
      c_ = start_;
    } else {
      c_.row = static_cast<int>(rng_.uniform_int(7, 12));
      c_.col = static_cast<int>(rng_.uniform_int(0, 4));
      c_.fuel = static_cast<int>(rng_.uniform_int(14, 18));
    }
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step("fuel_world");
    tx::StepResult r = apply(c_, order_[action], rng_);
    clock_.count(r);
    write(observation);
    return r;
  }

  std::vector<tx::Experience> seed_experiences() override {
    if (seeds_ == "none") return {};
    tx::Rng rng = txenv::seed_rng(seed_);
    std::vector<tx::Experience> out;
    // The code's seed block is a loop meant to run twice (the book's 8
    // seeds) that runs once (its 4).
    const int rounds = seeds_ == "code" ? 1 : 2;
    for (int i = 0; i < rounds; ++i) {
      const int last_fuel = code_tank_ ? 0 : 1;  // one step from running out
      const int seed_fuel_max = std::min(40, max_fuel_);  // the code's 40, inside a smaller tank
      out.push_back(make_seed({goal_row_, goal_col_, static_cast<int>(rng.uniform_int(2, seed_fuel_max))}, rng));
      out.push_back(make_seed({0, static_cast<int>(rng.uniform_int(1, 29)),
                               static_cast<int>(rng.uniform_int(2, seed_fuel_max))}, rng));
      out.push_back(make_seed({kMaxRow, static_cast<int>(rng.uniform_int(1, 29)),
                               static_cast<int>(rng.uniform_int(2, seed_fuel_max))}, rng));
      out.push_back(make_seed({static_cast<int>(rng.uniform_int(1, 19)),
                               static_cast<int>(rng.uniform_int(1, 22)), last_fuel}, rng));
    }
    return out;
  }

 private:
  void read_world(const tx::Params& p) {
    const std::vector<double> costs = p.get_real_list("station_costs");
    if (costs.empty()) {
      station_base_row0_ = high_ ? -13 : -21;
      station_base_top_ = high_ ? -10 : -18;
      station_slope_ = high_ ? 5 : 1;
    } else {
      if (costs.size() != 3) p.fail("station_costs", "expected [ROW 0 base, ROW 20 base, a] or []");
      if (high_) p.fail("variation", "'high' conflicts with station_costs (give one or the other)");
      station_base_row0_ = costs[0];
      station_base_top_ = costs[1];
      station_slope_ = costs[2];
    }
    const std::vector<long long> goal = p.get_int_list("goal");
    if (!goal.empty()) {
      if (goal.size() != 2) p.fail("goal", "expected [ROW, COL] or []");
      if (goal[0] < 1 || goal[0] > kMaxRow - 1 || goal[1] < 0 || goal[1] > kMaxCol)
        p.fail("goal", "ROW must lie in 1..19 (off the station rows) and COL in 0..30");
      goal_row_ = static_cast<int>(goal[0]);
      goal_col_ = static_cast<int>(goal[1]);
    }
    max_fuel_ = p.get<int32_t>("max_fuel");
    refuel_ = p.get<int32_t>("refuel");
  }
  bool dead(int fuel) const { return code_tank_ ? fuel < 0 : fuel <= 0; }
  bool terminal(const Cell& c) const {
    return (c.row == goal_row_ && c.col == goal_col_) || dead(c.fuel);
  }
  // Equation 18; ROW 20 is the book's "bottom" row, ROW 0 its "top" row.
  double station_cost(int row, int col) const {
    return (row == kMaxRow ? station_base_top_ : station_base_row0_) - (col % 5) * station_slope_;
  }

  // One step of docs/domains/fuel_world.md, in the code's order of operations.
  tx::StepResult apply(Cell& c, int dir, tx::Rng& rng) const {
    tx::StepResult r;
    if (terminal(c)) {  // only reachable for the goal seed: nothing happens
      r.terminated = true;
      return r;
    }
    const bool station = c.row == 0 || c.row == kMaxRow;
    c.fuel -= 1;
    if (station) c.fuel += refuel_;
    c.fuel = std::min(c.fuel, max_fuel_);
    if (stochastic_ && rng.bernoulli(0.2)) dir = (dir + (rng.bernoulli(0.5) ? 1 : 7)) % 8;
    const double move_cost = dir % 2 == 0 ? -1.0 : -1.4;
    if (dead(c.fuel)) r.reward = kDeathReward;
    else if (station) r.reward = station_cost(c.row, c.col) + (add_station_ ? move_cost : 0.0);
    else r.reward = move_cost;
    // Each axis of a move is blocked separately by the border.
    const int nr = c.row + kDRow[dir], nc = c.col + kDCol[dir];
    if (nr >= 0 && nr <= kMaxRow) c.row = nr;
    if (nc >= 0 && nc <= kMaxCol) c.col = nc;
    r.terminated = terminal(c);
    return r;
  }

  // A random action from `c` (the action is drawn before the step's noise).
  tx::Experience make_seed(Cell c, tx::Rng& rng) const {
    const uint32_t action = static_cast<uint32_t>(rng.uniform_int(0, 7));
    return txenv::experience_through(
        c, action,
        [](const Cell& x) { return std::vector<double>{double(x.row), double(x.col), double(x.fuel)}; },
        [&](Cell& x) { return apply(x, order_[action], rng); });
  }

  void write(double* o) const {
    o[0] = c_.row;
    o[1] = c_.col;
    o[2] = c_.fuel;
  }

  bool high_, stochastic_;
  const int* order_;
  bool code_tank_, add_station_;
  std::string seeds_;
  uint64_t seed_;
  tx::EpisodeClock clock_;
  bool fixed_start_ = false;
  Cell start_;
  // Equation 18's constants, the goal and the tank, set by read_world.
  double station_base_row0_ = 0, station_base_top_ = 0, station_slope_ = 0;
  int goal_row_ = kBookGoalRow, goal_col_ = kBookGoalCol;
  int max_fuel_ = 0, refuel_ = 0;
  tx::Rng rng_;
  Cell c_;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(FuelWorld)
