// Taxi (Dietterich 1998; book Section 2.2.3, 6.1.2, 6.4, Table 6.1 / B.8).
// Facts: docs/domains/taxi.md. Map and walls use the shared grid model of
// docs/domains.md (ROW 0 = south).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "../common/grid.hpp"
#include "texplore/sdk.hpp"

namespace {

using txenv::grid::Dir;
namespace grid = txenv::grid;

constexpr double kFickleProbability = 0.3;
// The letters whose landmark indices are the code's (0 = R, 1 = B, 2 = G,
// 3 = Y); other letters of a drawn map follow alphabetically.
constexpr const char* kCodeLandmarkOrder = "RBGY";

// Internal action codes; the two orderings map onto them.
enum Act { NORTH = 0, SOUTH = 1, EAST = 2, WEST = 3, PICKUP = 4, DROPOFF = 5 };
constexpr Act kBookActions[6] = {EAST, WEST, NORTH, SOUTH, PICKUP, DROPOFF};
constexpr Act kCodeActions[6] = {NORTH, SOUTH, EAST, WEST, PICKUP, DROPOFF};

// Dietterich's 5 x 5 map in the `layout` format, north row first.
const std::vector<std::string> kDietterichMap = {"R: | : :G", " : | : : ", " : : : : ", " | : | : ",
                                                 "Y| : |B: "};

struct TaxiMap {
  grid::Walls walls{1, 1};
  std::vector<std::pair<int, int>> landmarks;  // (ROW, COL) by index
};

// Reads a map drawn in Dietterich's style: cell rows "R: | : :G" (cells at
// even positions: ' ' or '.' floor, a capital letter a landmark; between
// them ':' open or '|' a wall) and, between two cell rows, optional wall
// rows holding '-' under each cell whose south side is walled ("-- -" ...,
// the odd positions are ignored). `key` names the parameter in errors.
TaxiMap read_taxi_map(const std::vector<std::string>& lines, const tx::Params& p, const std::string& key) {
  std::vector<std::string> cell_rows;
  std::vector<std::string> wall_below;  // per cell row: the wall row under it ("" = none)
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find('-') != std::string::npos) {
      if (cell_rows.empty() || !wall_below.back().empty() || i + 1 == lines.size())
        p.fail(key, "row " + std::to_string(i) + " is a wall row ('-') that does not lie between two cell rows");
      wall_below.back() = lines[i];
    } else {
      cell_rows.push_back(lines[i]);
      wall_below.emplace_back();
    }
  }
  const int rows = static_cast<int>(cell_rows.size());
  const size_t width = cell_rows[0].size();
  if (width % 2 == 0) p.fail(key, "row 0 has " + std::to_string(width) + " characters; a row of n cells has 2n - 1");
  const int cols = static_cast<int>((width + 1) / 2);
  TaxiMap m;
  m.walls = grid::Walls(rows, cols);
  std::vector<std::pair<char, std::pair<int, int>>> found;
  for (int i = 0; i < rows; ++i) {
    const std::string& line = cell_rows[static_cast<size_t>(i)];
    const int r = rows - 1 - i;  // the first row is the north row
    if (line.size() != width)
      p.fail(key, "cell row " + std::to_string(i) + " has " + std::to_string(line.size()) + " characters, row 0 has " +
                      std::to_string(width) + " (every cell row needs as many)");
    for (int c = 0; c < cols; ++c) {
      const char ch = line[static_cast<size_t>(2 * c)];
      if (ch >= 'A' && ch <= 'Z') {
        for (const auto& f : found)
          if (f.first == ch) p.fail(key, "landmark '" + std::string(1, ch) + "' is drawn twice");
        found.push_back({ch, {r, c}});
      } else if (ch != ' ' && ch != '.') {
        p.fail(key, "cell row " + std::to_string(i) + ", cell " + std::to_string(c) + ": unknown cell '" +
                        std::string(1, ch) + "' (expected ' ', '.' or a capital letter, a landmark)");
      }
      if (c + 1 == cols) break;
      const char sep = line[static_cast<size_t>(2 * c + 1)];
      if (sep == '|') m.walls.wall_east_of(r, c);
      else if (sep != ':' && sep != ' ')
        p.fail(key, "cell row " + std::to_string(i) + ", between cells " + std::to_string(c) + " and " +
                        std::to_string(c + 1) + ": unknown separator '" + std::string(1, sep) +
                        "' (expected ':' open or '|' wall)");
    }
    const std::string& below = wall_below[static_cast<size_t>(i)];
    for (int c = 0; c < cols && !below.empty(); ++c)
      if (static_cast<size_t>(2 * c) < below.size() && below[static_cast<size_t>(2 * c)] == '-')
        m.walls.wall_north_of(r - 1, c);
  }
  if (found.size() < 2) p.fail(key, "needs at least two landmarks (capital letters), found " + std::to_string(found.size()));
  auto rank = [](char ch) {
    const char* code = std::strchr(kCodeLandmarkOrder, ch);
    return code ? static_cast<int>(code - kCodeLandmarkOrder) : 4 + (ch - 'A');
  };
  std::sort(found.begin(), found.end(), [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
  for (const auto& f : found) m.landmarks.push_back(f.second);
  return m;
}

TaxiMap taxi_map(const tx::Params& p) {
  const std::vector<std::string> drawn = p.get_string_list("layout");
  return read_taxi_map(drawn.empty() ? kDietterichMap : drawn, p, "layout");
}

class Taxi : public tx::Env {
 public:
  explicit Taxi(const tx::Context& ctx)
      : map_(taxi_map(ctx.params())),
        in_taxi_(static_cast<int>(map_.landmarks.size())),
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
        "map (`layout` draws others): walls between COL 0|1 and 2|3 on rows 0-1 and between COL 1|2 on rows 3-4 (ROW 0 = "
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
            tx::param::string_list(
                "layout", "[]",
                "The map drawn in Dietterich's style, one string per cell row, north row first: "
                "cells at even positions (' ' or '.' floor, a capital letter a landmark), between "
                "them ':' open or '|' a wall, e.g. the default 'R: | : :G', ' : | : : ', ' : : : "
                ": ', ' | : | : ', 'Y| : |B: '. A row containing '-' between two cell rows walls "
                "the south side of each cell above a '-'. Landmark indices: R, B, G, Y first in "
                "that order (the code's), then other letters alphabetically; PASSENGER n = in the "
                "taxi for n landmarks. [] = Dietterich's map."),
        }};
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_);
    const double max_row = map_.walls.rows() - 1, max_col = map_.walls.cols() - 1;
    if (book_order_) {
      s.features = {{"X", 0, max_col, true}, {"Y", 0, max_row, true}};
      s.actions = {"EAST", "WEST", "NORTH", "SOUTH", "PICK-UP", "DROP-OFF"};
    } else {
      s.features = {{"ROW", 0, max_row, true}, {"COL", 0, max_col, true}};
      s.actions = {"NORTH", "SOUTH", "EAST", "WEST", "PICK-UP", "DROP-OFF"};
    }
    s.features.push_back({"PASSENGER", 0, double(in_taxi_), true});
    s.features.push_back({"DESTINATION", 0, double(in_taxi_ - 1), true});
    s.reward_min = -10;
    s.reward_max = 20;
    s.discount = 0.99;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    row_ = static_cast<int>(rng_.uniform_int(0, map_.walls.rows() - 1));
    col_ = static_cast<int>(rng_.uniform_int(0, map_.walls.cols() - 1));
    passenger_ = static_cast<int>(rng_.uniform_int(0, in_taxi_ - 1));
    do {
      destination_ = static_cast<int>(rng_.uniform_int(0, in_taxi_ - 1));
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
        if (passenger_ != in_taxi_ && at_landmark(passenger_)) {
          passenger_ = in_taxi_;
          fickle_pending_ = stochastic_;
          r.reward = -1;
        } else {
          r.reward = -10;
        }
        break;
      case DROPOFF:
        if (passenger_ == in_taxi_ && at_landmark(destination_)) {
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
        const bool moved = map_.walls.move(row_, col_, d);
        r.reward = -1;
        if (moved && fickle_pending_) {
          // The code's fickle passenger: one chance, on the first move that
          // succeeds after the pick-up, to switch to another landmark.
          fickle_pending_ = false;
          if (rng_.bernoulli(kFickleProbability)) {
            int d2 = static_cast<int>(rng_.uniform_int(0, in_taxi_ - 2));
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
    for (int i = 0; i < in_taxi_; ++i) {
      const int lr = map_.landmarks[static_cast<size_t>(i)].first, lc = map_.landmarks[static_cast<size_t>(i)].second;
      tx::Experience drop;
      drop.state = obs_of(lr, lc, in_taxi_, i);
      drop.action = action_index(DROPOFF);
      drop.next_state = obs_of(lr, lc, i, i);
      drop.reward = 20;
      drop.terminal = true;
      out.push_back(drop);
      int dest = static_cast<int>(rng.uniform_int(0, in_taxi_ - 2));
      if (dest >= i) ++dest;  // DESTINATION != i [CHOICE]
      tx::Experience pick;
      pick.state = obs_of(lr, lc, i, dest);
      pick.action = action_index(PICKUP);
      pick.next_state = obs_of(lr, lc, in_taxi_, dest);
      pick.reward = -1;
      pick.terminal = false;
      out.push_back(pick);
    }
    return out;
  }

 private:
  bool at_landmark(int i) const { return std::make_pair(row_, col_) == map_.landmarks[static_cast<size_t>(i)]; }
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

  TaxiMap map_;
  int in_taxi_;  // PASSENGER's "in the taxi" value: the number of landmarks
  bool book_order_, stochastic_, landmark_seeds_;
  uint64_t seed_stream_;
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  int row_ = 0, col_ = 0, passenger_ = 0, destination_ = 1;
  bool fickle_pending_ = false;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(Taxi)
