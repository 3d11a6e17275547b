// Taxi (Dietterich 1998; book Section 2.2.3, 6.1.2, 6.4, Table 6.1 / B.8).
// Facts: docs/domains/taxi.md. Map and walls use the shared grid model of
// docs/domains.md (ROW 0 = south).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "../common/grid.hpp"
#include "texplore/sdk.hpp"

namespace {

using txenv::grid::Dir;
namespace grid = txenv::grid;

constexpr int kSize = 5;
constexpr int kInTaxi = 4;
// Landmarks by index (code order): 0 = R, 1 = B, 2 = G, 3 = Y, as (ROW, COL).
constexpr int kLandRow[4] = {4, 0, 4, 0};
constexpr int kLandCol[4] = {0, 3, 4, 0};
constexpr double kFickleProbability = 0.3;

// Internal action codes; the two orderings map onto them.
enum Act { NORTH = 0, SOUTH = 1, EAST = 2, WEST = 3, PICKUP = 4, DROPOFF = 5 };
constexpr Act kBookActions[6] = {EAST, WEST, NORTH, SOUTH, PICKUP, DROPOFF};
constexpr Act kCodeActions[6] = {NORTH, SOUTH, EAST, WEST, PICKUP, DROPOFF};

grid::Walls dietterich_walls() {
  grid::Walls w(kSize, kSize);
  for (int r : {0, 1}) {
    w.wall_east_of(r, 0);
    w.wall_east_of(r, 2);
  }
  for (int r : {3, 4}) w.wall_east_of(r, 1);
  return w;
}

class Taxi : public tx::Env {
 public:
  explicit Taxi(const tx::Context& ctx)
      : walls_(dietterich_walls()),
        book_order_(ctx.params().get_string("ordering") == "book"),
        stochastic_(ctx.params().get_bool("stochastic")),
        landmark_seeds_(ctx.params().get_string("seeds") == "landmarks"),
        seed_stream_(ctx.seed()),
        clock_(tx::read_max_steps(ctx.params())) {
    double obs[4];
    reset(ctx.seed(), obs);
  }

  static tx::Info info() {
    return {
        "taxi", "1.0.0",
        "Taxi (Dietterich 1998; book Sections 6.1.2 and 6.4, Table B.8) on Dietterich's 5 x 5 "
        "map: walls between COL 0|1 and 2|3 on rows 0-1 and between COL 1|2 on rows 3-4 (ROW 0 = "
        "south); landmarks R (4,0), B (0,3), G (4,4), Y (0,0) with indices 0-3; PASSENGER 0-3 = "
        "waiting there, 4 = in the taxi. Rewards: -1 per move (also when blocked), -1 for a "
        "correct PICK-UP, -10 for a PICK-UP or DROP-OFF that is not legal, +20 for dropping the "
        "passenger at the destination (terminal). Start: taxi uniform, passenger uniform over the "
        "landmarks, destination uniform over the others. Departures: features and actions are in "
        "the BOOK's order by default (X, Y, PASSENGER, DESTINATION; EAST, WEST, NORTH, SOUTH, "
        "PICK-UP, DROP-OFF) [DISAGREE, ordering: code gives ROW, COL, ... and N, S, E, W, ...]; "
        "the classic DETERMINISTIC Taxi by default [CHOICE]: stochastic: true "
        "gives the code's default mode (0.8/0.1/0.1 slips and a fickle passenger whose "
        "destination changes with probability 0.3 on the taxi's first successful move after a "
        "pick-up). No seeds by default (Section 6.1.2); seeds: landmarks gives the 8 of Section "
        "6.4 with pick-up destinations drawn different from the landmark [CHOICE]. Discount 0.99 "
        "(the book gives none; the code's default). Cap 1000 (the code's MAXSTEPS).",
        {
            tx::param::string("ordering", "book",
                              "Feature and action order: 'book' (X, Y, PASSENGER, DESTINATION; "
                              "EAST, WEST, NORTH, SOUTH, PICK-UP, DROP-OFF) or 'code' (ROW, COL, "
                              "PASSENGER, DESTINATION; NORTH, SOUTH, EAST, WEST, PICK-UP, "
                              "DROP-OFF).")
                .one_of("book|code"),
            tx::param::boolean("stochastic", "false",
                               "The code's stochastic mode: moves 0.8 intended / 0.1 each "
                               "perpendicular, and the fickle passenger (p = 0.3). false = the "
                               "classic deterministic Taxi."),
            tx::param::string("seeds", "none",
                              "Seed experiences: 'none' (Section 6.1.2) or 'landmarks' (Section "
                              "6.4: per landmark one DROP-OFF success, +20, and one PICK-UP, -1).")
                .one_of("none|landmarks"),
            tx::max_steps_param("1000", "Episode cap in steps; reaching it truncates. 0 = no cap."),
        }};
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_);
    if (book_order_) {
      s.features = {{"X", 0, 4, true}, {"Y", 0, 4, true}};
      s.actions = {"EAST", "WEST", "NORTH", "SOUTH", "PICK-UP", "DROP-OFF"};
    } else {
      s.features = {{"ROW", 0, 4, true}, {"COL", 0, 4, true}};
      s.actions = {"NORTH", "SOUTH", "EAST", "WEST", "PICK-UP", "DROP-OFF"};
    }
    s.features.push_back({"PASSENGER", 0, 4, true});
    s.features.push_back({"DESTINATION", 0, 3, true});
    s.reward_min = -10;
    s.reward_max = 20;
    s.discount = 0.99;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    row_ = static_cast<int>(rng_.uniform_int(0, kSize - 1));
    col_ = static_cast<int>(rng_.uniform_int(0, kSize - 1));
    passenger_ = static_cast<int>(rng_.uniform_int(0, 3));
    do {
      destination_ = static_cast<int>(rng_.uniform_int(0, 3));
    } while (destination_ == passenger_);
    fickle_pending_ = false;
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step("taxi");
    const Act a = (book_order_ ? kBookActions : kCodeActions)[action];
    tx::StepResult r;
    switch (a) {
      case PICKUP:
        if (passenger_ != kInTaxi && at_landmark(passenger_)) {
          passenger_ = kInTaxi;
          fickle_pending_ = stochastic_;
          r.reward = -1;
        } else {
          r.reward = -10;
        }
        break;
      case DROPOFF:
        if (passenger_ == kInTaxi && at_landmark(destination_)) {
          passenger_ = destination_;
          r.reward = 20;
          r.terminated = true;
        } else {
          r.reward = -10;
        }
        break;
      default: {
        Dir d = static_cast<Dir>(a);
        if (stochastic_) d = grid::noisy(d, rng_);
        const bool moved = walls_.move(row_, col_, d);
        r.reward = -1;
        if (moved && fickle_pending_) {
          // The code's fickle passenger: one chance, on the first move that
          // succeeds after the pick-up, to switch to another landmark.
          fickle_pending_ = false;
          if (rng_.bernoulli(kFickleProbability)) {
            int d2 = static_cast<int>(rng_.uniform_int(0, 2));
            if (d2 >= destination_) ++d2;
            destination_ = d2;
          }
        }
        break;
      }
    }
    clock_.count(r);
    write(observation);
    return r;
  }

  std::vector<tx::Experience> seed_experiences() override {
    if (!landmark_seeds_) return {};
    tx::Rng rng(seed_stream_, 1);  // same seeds on every call
    std::vector<tx::Experience> out;
    for (int i = 0; i < 4; ++i) {
      tx::Experience drop;
      drop.state = obs_of(kLandRow[i], kLandCol[i], kInTaxi, i);
      drop.action = action_index(DROPOFF);
      drop.next_state = obs_of(kLandRow[i], kLandCol[i], i, i);
      drop.reward = 20;
      drop.terminal = true;
      out.push_back(drop);
      int dest = static_cast<int>(rng.uniform_int(0, 2));
      if (dest >= i) ++dest;  // DESTINATION != i [CHOICE]
      tx::Experience pick;
      pick.state = obs_of(kLandRow[i], kLandCol[i], i, dest);
      pick.action = action_index(PICKUP);
      pick.next_state = obs_of(kLandRow[i], kLandCol[i], kInTaxi, dest);
      pick.reward = -1;
      pick.terminal = false;
      out.push_back(pick);
    }
    return out;
  }

 private:
  bool at_landmark(int i) const { return row_ == kLandRow[i] && col_ == kLandCol[i]; }
  uint32_t action_index(Act a) const {
    const Act* table = book_order_ ? kBookActions : kCodeActions;
    for (uint32_t i = 0; i < 6; ++i)
      if (table[i] == a) return i;
    return 0;
  }
  std::vector<double> obs_of(int row, int col, int passenger, int destination) const {
    if (book_order_) return {double(col), double(row), double(passenger), double(destination)};
    return {double(row), double(col), double(passenger), double(destination)};
  }
  void write(double* o) const {
    const std::vector<double> v = obs_of(row_, col_, passenger_, destination_);
    for (size_t i = 0; i < v.size(); ++i) o[i] = v[i];
  }

  grid::Walls walls_;
  bool book_order_, stochastic_, landmark_seeds_;
  uint64_t seed_stream_;
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  int row_ = 0, col_ = 0, passenger_ = 0, destination_ = 1;
  bool fickle_pending_ = false;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Taxi)
