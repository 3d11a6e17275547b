// Light World (Konidaris and Barto 2007; book Section 6.2.2, Table 6.3 /
// B.10) and the episodic variant of Section 6.3.2 used for LEO. Facts:
// docs/domains/light_world.md (rooms, movement and object rules from the code).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "../common/grid.hpp"
#include "texplore/sdk.hpp"

namespace {

namespace grid = txenv::grid;

// Room geometry, H x W including the boundary; (y, x) with y = 0 the south
// wall and x = 0 the west wall (docs/domains/light_world.md).
struct Room {
  int h, w;
  bool has_key;
  int lock_y, lock_x;
  int door_y, door_x;
  grid::Dir exit;         // direction that leaves through the open door
  int entry_y, entry_x;   // where the agent appears in the NEXT room
};
const std::vector<Room> kBookRooms = {
    {8, 7, true, 2, 6, 5, 6, grid::EAST, 3, 0},   // room 0 -> room 1 at (3,0)
    {6, 5, true, 0, 3, 0, 1, grid::SOUTH, 7, 1},  // room 1 -> room 2 at (7,1)
    {8, 5, false, 3, 4, 3, 0, grid::WEST, 3, 6},  // room 2 -> room 3 at (3,6)
    {6, 7, true, 0, 4, 5, 2, grid::NORTH, 0, 2},  // room 3 -> room 0 at (0,2)
};

// Rooms drawn in YAML (`rooms`): each room one string per row, north row
// first, rooms separated by an empty string. '#' wall, '.' interior, and on
// the wall ring (not a corner) 'L' the lock, 'D' the door (its side gives
// the exit direction), 'E' where the agent appears on entering the room
// from the previous one (room 0 is entered from the last). The interior is
// everything inside the ring and must be all '.'.
std::vector<Room> read_rooms(const tx::Params& p) {
  const std::vector<std::string> lines = p.get_string_list("rooms");
  const std::vector<long long> keyless = p.get_int_list("keyless_rooms");
  if (lines.empty()) {
    if (!keyless.empty()) p.fail("keyless_rooms", "applies only to drawn rooms (give rooms too)");
    return kBookRooms;
  }
  std::vector<std::vector<std::string>> drawings(1);
  for (const std::string& line : lines) {
    if (line.empty()) drawings.emplace_back();
    else drawings.back().push_back(line);
  }
  std::vector<Room> rooms;
  std::vector<std::pair<int, int>> entries;
  for (size_t k = 0; k < drawings.size(); ++k) {
    const std::vector<std::string>& d = drawings[k];
    const std::string where = "room " + std::to_string(k);
    if (d.size() < 3 || d[0].size() < 3)
      p.fail("rooms", where + " is smaller than 3 x 3 (a wall ring around at least one interior cell)");
    Room r{};
    r.h = static_cast<int>(d.size());
    r.w = static_cast<int>(d[0].size());
    r.has_key = true;
    int locks = 0, doors = 0, entry_count = 0;
    std::pair<int, int> entry{0, 0};
    for (int i = 0; i < r.h; ++i) {
      const std::string& row = d[static_cast<size_t>(i)];
      if (static_cast<int>(row.size()) != r.w)
        p.fail("rooms", where + ", row " + std::to_string(i) + " has " + std::to_string(row.size()) +
                            " cells, row 0 has " + std::to_string(r.w) + " (every row needs as many)");
      const int y = r.h - 1 - i;
      for (int x = 0; x < r.w; ++x) {
        const char ch = row[static_cast<size_t>(x)];
        const bool ring = y == 0 || y == r.h - 1 || x == 0 || x == r.w - 1;
        const bool corner = (y == 0 || y == r.h - 1) && (x == 0 || x == r.w - 1);
        const std::string cell = where + ", row " + std::to_string(i) + ", column " + std::to_string(x);
        if (!ring) {
          if (ch != '.') p.fail("rooms", cell + ": '" + std::string(1, ch) + "' inside the room (the interior is all '.')");
          continue;
        }
        if (ch == '#') continue;
        if (ch != 'L' && ch != 'D' && ch != 'E')
          p.fail("rooms", cell + ": unknown wall cell '" + std::string(1, ch) + "' (expected '#', 'L', 'D' or 'E')");
        if (corner) p.fail("rooms", cell + ": '" + std::string(1, ch) + "' on a corner (it must touch the interior)");
        if (ch == 'L') ++locks, r.lock_y = y, r.lock_x = x;
        if (ch == 'E') ++entry_count, entry = {y, x};
        if (ch == 'D') {
          ++doors;
          r.door_y = y;
          r.door_x = x;
          r.exit = x == r.w - 1 ? grid::EAST : x == 0 ? grid::WEST : y == r.h - 1 ? grid::NORTH : grid::SOUTH;
        }
      }
    }
    if (locks != 1 || doors != 1 || entry_count != 1)
      p.fail("rooms", where + " needs exactly one 'L', one 'D' and one 'E' on its wall, found " + std::to_string(locks) +
                          ", " + std::to_string(doors) + " and " + std::to_string(entry_count));
    rooms.push_back(r);
    entries.push_back(entry);
  }
  for (size_t k = 0; k < rooms.size(); ++k) {
    rooms[k].entry_y = entries[(k + 1) % rooms.size()].first;
    rooms[k].entry_x = entries[(k + 1) % rooms.size()].second;
  }
  for (long long k : keyless) {
    if (k < 0 || k >= static_cast<long long>(rooms.size()))
      p.fail("keyless_rooms", "room " + std::to_string(k) + " is not drawn (rooms 0.." + std::to_string(rooms.size() - 1) + ")");
    rooms[static_cast<size_t>(k)].has_key = false;
  }
  return rooms;
}

// Internal action codes. Moves use grid::Dir values.
enum Act { A_NORTH = grid::NORTH, A_SOUTH = grid::SOUTH, A_EAST = grid::EAST,
           A_WEST = grid::WEST, A_PICKUP = 4, A_PRESS = 5 };
// Code order: NORTH, EAST, WEST, SOUTH, PICKUP, PRESS.
constexpr Act kCodeActions[6] = {A_NORTH, A_EAST, A_WEST, A_SOUTH, A_PICKUP, A_PRESS};
// Book order (Table 6.3): EAST, WEST, NORTH, SOUTH, PRESS, PICKUP.
constexpr Act kBookActions[6] = {A_EAST, A_WEST, A_NORTH, A_SOUTH, A_PRESS, A_PICKUP};

constexpr double kLeaveReward = 10.0;
constexpr long long kEpisodicCap = 2000;  // [CHOICE], Section 6.3.2's LEO task
constexpr const char* kEpisodicCapText = "2000";
constexpr double kMoveSuccess = 0.9;    // 0.05 to either side
constexpr double kObjectSuccess = 0.9;  // PICKUP / PRESS
constexpr size_t kNumFeatures = 17;     // ID, X, Y, KEY, LOCKED and 12 light sensors

class LightWorld : public tx::Env {
 public:
  explicit LightWorld(const tx::Context& ctx)
      : rooms_(read_rooms(ctx.params())),
        rooms_drawn_(!ctx.params().get_string_list("rooms").empty()),
        episodic_(ctx.params().get_string("variant") == "episodic"),
        book_order_(ctx.params().get_string("ordering") == "book"),
        book_sensors_(ctx.params().get_string("sensors") == "book"),
        stochastic_(ctx.params().get_bool("stochastic")),
        clock_(episodic_ ? tx::read_max_steps(ctx.params()) : 0) {
    // Value-based, not has(): a resolved configuration writes every default out.
    if (!episodic_ && ctx.params().get_int("max_steps") != kEpisodicCap)
      ctx.params().fail("max_steps",
                        "applies only to variant: episodic (the continuing Light World has no "
                        "episodes; the runner's step budget limits it)");
    double obs[17];
    reset(ctx.seed(), obs);
  }

  static tx::Info info() {
    return {
        "light_world", "1.0.0",
        "Light World (Konidaris and Barto 2007; book Section 6.2.2, Table B.10), with the room "
        "layouts, movement and object rules of the original code: four rooms "
        "visited cyclically, each with a lock, a door and (except room 2) a key redrawn "
        "uniformly in the interior on every reset and room entry. PICKUP on the key takes it, "
        "PRESS on the lock with the key opens the door, moving out through the open door "
        "enters the next room; both work with probability 0.9, moves go as intended with "
        "probability 0.9 and to either side with 0.05. 12 light sensors (key = RED, lock = "
        "GREEN, door = BLUE [CHOICE]) per cardinal direction: the book's values by default, 1 "
        "at the light falling linearly to 0 at 20 steps (1 - d/20) [DISAGREE; sensors: code "
        "gives the code's 10 - d], measured along one axis, 0 when the light is not in that "
        "direction; key lights go out once the key is held, door lights are on only while the "
        "door is open. Default variant: continuing (episodic = false), reward 0 per step and "
        "+10 on leaving a room, as in Section 6.2.2. variant: episodic is the LEO task of "
        "Section 6.3.2 (not in the code): the episode ends on leaving the first room, -1 per "
        "step and +10 on the leaving step (replacing the -1) [CHOICE], cap 2000 steps "
        "[CHOICE]. Features and actions in the book's order by default (ID, X, Y, KEY, LOCKED "
        "= 1 - door open, RED-E, RED-W, RED-N, RED-S, GREEN-..., BLUE-...; EAST, WEST, NORTH, "
        "SOUTH, PRESS, PICKUP) [DISAGREE; ordering: code gives Y, X, HAVE-KEY, DOOR-OPEN, "
        "ROOM-ID, KEY-N/E/W/S, LOCK-..., DOOR-... and NORTH, EAST, WEST, SOUTH, PICKUP, PRESS]. "
        "Reported bounds as the code's: X, Y [0, 8]; ROOM-ID [0, 3] (the code's HEAD; the 2015 "
        "code's 2 was a bug). Action rate 2.5 Hz (Section 6.2.2). No seeds. Discount 0.99 (not "
        "stated; the code's default). True model (org.texplore.env.true_model, for "
        "experiment.model_accuracy, the book's Fig. 6.8): step()'s rules with their chances; "
        "states drawn as a room, an object configuration an episode reaches (key lying, key held, "
        "door open), the key uniformly in the interior when it lies, and the agent uniformly on "
        "the interior, lock and door cells, and on the entry only as just entered [CHOICE].",
        {
            tx::param::string("variant", "continuing",
                              "'continuing': Section 6.2.2 (0 per step, +10 per room left, never "
                              "terminal). 'episodic': Section 6.3.2's LEO task (-1 per step, +10 "
                              "and terminal on leaving the first room).")
                .one_of("continuing|episodic"),
            tx::param::string("sensors", "book",
                              "Light sensor model: 'book' = 1 - d/20 (1 at the light, 0 at 20 "
                              "steps; continuous, [0, 1]); 'code' = 10 - d (whole numbers, [0, "
                              "10]). d is the distance along the sensor's axis in cells.")
                .one_of("book|code"),
            tx::param::string("ordering", "book",
                              "Feature and action order: 'book' (Table 6.3) or 'code' (the "
                              "original LightWorld).")
                .one_of("book|code"),
            tx::param::boolean("stochastic", "true",
                               "Noise: moves 0.9 intended / 0.05 each side; PICKUP and PRESS "
                               "succeed with probability 0.9. false = always as intended."),
            tx::max_steps_param(kEpisodicCapText,
                                   "Episode cap in steps of variant: episodic (reaching it "
                                   "truncates; 0 = no cap). variant: continuing has no episodes: "
                                   "any value but the default is refused there."),
            tx::param::string_list(
                "rooms", "[]",
                "The rooms drawn as YAML strings, north row first, rooms separated by an empty "
                "string ''; visited in order, cyclically. '#' wall and '.' interior (inside the "
                "wall ring, all '.'); on the ring, not on a corner: 'L' the lock, 'D' the door "
                "(leaving through its side), 'E' where the agent appears on entering from the "
                "previous room. X, Y are reported in [0, widest - 1] x [0, tallest - 1], ID in "
                "[0, rooms - 1]. [] = the code's four rooms."),
            tx::param::int_list("keyless_rooms", "[]",
                                "Drawn rooms without a key (their door opens with PRESS on the "
                                "lock alone, like the code's room 2). Only with rooms."),
        }};
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s;
    s.name = "light_world";
    const double rooms = static_cast<double>(rooms_.size());
    double max_x = 8, max_y = 8;  // the code's reported bounds for its rooms
    if (rooms_drawn_) {
      max_x = max_y = 0;
      for (const Room& r : rooms_) max_x = std::max(max_x, r.w - 1.0), max_y = std::max(max_y, r.h - 1.0);
    }
    const double smax = book_sensors_ ? 1.0 : 10.0;
    const bool sint = !book_sensors_;
    if (book_order_) {
      s.features = {{"ID", 0, rooms - 1, true}, {"X", 0, max_x, true},   {"Y", 0, max_y, true},
                    {"KEY", 0, 1, true},         {"LOCKED", 0, 1, true}};
      for (const char* colour : {"RED", "GREEN", "BLUE"})
        for (const char* dir : {"E", "W", "N", "S"})
          s.features.push_back({std::string(colour) + "-" + dir, 0, smax, sint});
      s.actions = {"EAST", "WEST", "NORTH", "SOUTH", "PRESS", "PICKUP"};
    } else {
      s.features = {{"Y", 0, max_y, true},     {"X", 0, max_x, true}, {"HAVE-KEY", 0, 1, true},
                    {"DOOR-OPEN", 0, 1, true}, {"ROOM-ID", 0, rooms - 1, true}};
      for (const char* object : {"KEY", "LOCK", "DOOR"})
        for (const char* dir : {"N", "E", "W", "S"})
          s.features.push_back({std::string(object) + "-" + dir, 0, smax, sint});
      s.actions = {"NORTH", "EAST", "WEST", "SOUTH", "PICKUP", "PRESS"};
    }
    s.reward_min = episodic_ ? -1.0 : 0.0;
    s.reward_max = kLeaveReward;
    s.discount = 0.99;
    s.episodic = episodic_;
    s.max_steps = clock_.cap();
    s.action_rate_hz = 2.5;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    room_ = 0;
    y_ = static_cast<int>(rng_.uniform_int(1, rooms_[0].h - 2));
    x_ = static_cast<int>(rng_.uniform_int(1, rooms_[0].w - 2));
    have_key_ = !rooms_[0].has_key;  // a keyless first room: as if held, as on entering it
    door_open_ = false;
    place_key();
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step("light_world");
    const Act a = (book_order_ ? kBookActions : kCodeActions)[action];
    tx::StepResult r;
    r.reward = episodic_ ? -1.0 : 0.0;
    const Room& room = rooms_[static_cast<size_t>(room_)];
    if (a == A_PICKUP || a == A_PRESS) {
      const bool works = !stochastic_ || rng_.bernoulli(kObjectSuccess);
      if (works && a == A_PICKUP && !have_key_ && y_ == key_y_ && x_ == key_x_) have_key_ = true;
      if (works && a == A_PRESS && have_key_ && y_ == room.lock_y && x_ == room.lock_x)
        door_open_ = true;
    } else {
      grid::Dir d = static_cast<grid::Dir>(a);
      if (stochastic_) d = grid::noisy(d, rng_, 1.0 - kMoveSuccess);
      if (door_open_ && y_ == room.door_y && x_ == room.door_x && d == room.exit) {
        r.reward = kLeaveReward;
        if (episodic_) r.terminated = true;  // Section 6.3.2: leaving the first room ends it
        enter_next_room();
      } else {
        move(d);
      }
    }
    clock_.count(r);
    write(observation);
    return r;
  }

  // TX_ENV_EXT_TRUE_MODEL (the book's Fig. 6.8 scores models against it):
  // step()'s rules with their chances enumerated instead of drawn. A move
  // out through the open door has an outcome per cell the next room's key
  // may be redrawn on.
  uint32_t true_model_outcomes() const override { return static_cast<uint32_t>(3 * largest_interior() + 2); }
  void sample_transitions(tx::Rng& rng, uint32_t action, double* state, std::vector<double>& outcomes) const override {
    LightWorld w(*this);
    w.draw_state(rng);
    w.write(state);
    const size_t n = kNumFeatures;
    std::vector<double> obs(n);
    const double base_reward = episodic_ ? -1.0 : 0.0;
    auto emit = [&](const LightWorld& x, double p, double reward, bool terminal) {
      x.write(obs.data());
      outcomes.push_back(p);
      outcomes.push_back(reward);
      outcomes.push_back(terminal ? 1.0 : 0.0);
      outcomes.insert(outcomes.end(), obs.begin(), obs.end());
    };
    const Act a = (book_order_ ? kBookActions : kCodeActions)[action];
    const Room& room = w.rooms_[static_cast<size_t>(w.room_)];
    if (a == A_PICKUP || a == A_PRESS) {
      const double works = stochastic_ ? kObjectSuccess : 1.0;
      LightWorld done(w);
      if (a == A_PICKUP && !w.have_key_ && w.y_ == w.key_y_ && w.x_ == w.key_x_) done.have_key_ = true;
      if (a == A_PRESS && w.have_key_ && w.y_ == room.lock_y && w.x_ == room.lock_x) done.door_open_ = true;
      emit(done, works, base_reward, false);
      if (works < 1.0) emit(w, 1.0 - works, base_reward, false);
      return;
    }
    const grid::Dir intended = static_cast<grid::Dir>(a);
    const double slip = stochastic_ ? 1.0 - kMoveSuccess : 0.0;
    const std::pair<grid::Dir, double> moves[3] = {{intended, 1.0 - slip},
                                                   {grid::perpendicular(intended, false), slip / 2},
                                                   {grid::perpendicular(intended, true), slip / 2}};
    for (const auto& [d, p] : moves) {
      if (p <= 0) continue;
      LightWorld next(w);
      if (w.door_open_ && w.y_ == room.door_y && w.x_ == room.door_x && d == room.exit) {
        next.move_to_next_room();
        const Room& r = next.rooms_[static_cast<size_t>(next.room_)];
        if (next.have_key_) {
          emit(next, p, kLeaveReward, episodic_);
          continue;
        }
        const double cells = static_cast<double>((r.h - 2) * (r.w - 2));
        for (int ky = 1; ky <= r.h - 2; ++ky)
          for (int kx = 1; kx <= r.w - 2; ++kx) {
            next.key_y_ = ky;
            next.key_x_ = kx;
            emit(next, p / cells, kLeaveReward, episodic_);
          }
      } else {
        next.move(d);
        emit(next, p, base_reward, false);
      }
    }
  }

 private:
  bool interior(int y, int x) const {
    const Room& r = rooms_[static_cast<size_t>(room_)];
    return y >= 1 && y <= r.h - 2 && x >= 1 && x <= r.w - 2;
  }
  bool lock_or_door(int y, int x) const {
    const Room& r = rooms_[static_cast<size_t>(room_)];
    return (y == r.lock_y && x == r.lock_x) || (y == r.door_y && x == r.door_x);
  }
  void move(grid::Dir d) {
    const int ty = y_ + grid::d_row(d), tx = x_ + grid::d_col(d);
    // From the interior: to another interior cell, or onto the lock or door
    // in that wall (a closed door can be stood on). From a wall cell (lock,
    // door, entry): only back inward.
    const bool ok = interior(y_, x_) ? (interior(ty, tx) || lock_or_door(ty, tx)) : interior(ty, tx);
    if (ok) y_ = ty, x_ = tx;
  }
  void enter_next_room() {
    move_to_next_room();
    place_key();
  }
  void move_to_next_room() {
    const Room& from = rooms_[static_cast<size_t>(room_)];
    y_ = from.entry_y;
    x_ = from.entry_x;
    room_ = (room_ + 1) % static_cast<int>(rooms_.size());
    have_key_ = !rooms_[static_cast<size_t>(room_)].has_key;  // room 2 has no key: as if held
    door_open_ = false;
  }
  // A state of the domain for the true model: a room, then a configuration
  // of its objects uniformly among those an episode reaches (key lying and
  // door locked, key held and door locked, key held and door open; a
  // keyless room only the last two), the key uniformly in the interior when
  // it lies, and the agent uniformly on a cell it can stand on (the
  // interior, the lock and the door; the entry only as just entered: door
  // locked, and the key lying unless the room has none) [CHOICE].
  void draw_state(tx::Rng& rng) {
    room_ = static_cast<int>(rng.uniform_int(0, static_cast<int64_t>(rooms_.size()) - 1));
    const Room& r = rooms_[static_cast<size_t>(room_)];
    const int config = static_cast<int>(rng.uniform_int(r.has_key ? 0 : 1, 2));
    have_key_ = config >= 1;
    door_open_ = config == 2;
    if (!have_key_) {
      key_y_ = static_cast<int>(rng.uniform_int(1, r.h - 2));
      key_x_ = static_cast<int>(rng.uniform_int(1, r.w - 2));
    }
    const Room& before = rooms_[static_cast<size_t>((room_ + static_cast<int>(rooms_.size()) - 1) %
                                                    static_cast<int>(rooms_.size()))];
    const int64_t inner = static_cast<int64_t>(r.h - 2) * (r.w - 2);
    const bool as_entered = config == (r.has_key ? 0 : 1);
    const int64_t cell = rng.uniform_int(0, inner + (as_entered ? 2 : 1));
    if (cell < inner) {
      y_ = 1 + static_cast<int>(cell / (r.w - 2));
      x_ = 1 + static_cast<int>(cell % (r.w - 2));
    } else if (cell == inner) {
      y_ = r.lock_y, x_ = r.lock_x;
    } else if (cell == inner + 1) {
      y_ = r.door_y, x_ = r.door_x;
    } else {
      y_ = before.entry_y, x_ = before.entry_x;
    }
  }
  size_t largest_interior() const {
    size_t most = 1;
    for (const Room& r : rooms_) most = std::max(most, static_cast<size_t>((r.h - 2) * (r.w - 2)));
    return most;
  }
  void place_key() {
    const Room& r = rooms_[static_cast<size_t>(room_)];
    if (!r.has_key || have_key_) return;
    key_y_ = static_cast<int>(rng_.uniform_int(1, r.h - 2));
    key_x_ = static_cast<int>(rng_.uniform_int(1, r.w - 2));
  }
  // Sensor for a light at (oy, ox), looking `d` from the agent.
  double sense(bool visible, int oy, int ox, grid::Dir d) const {
    if (!visible) return 0.0;
    int dist = -1;
    switch (d) {
      case grid::NORTH: dist = oy >= y_ ? oy - y_ : -1; break;
      case grid::SOUTH: dist = oy <= y_ ? y_ - oy : -1; break;
      case grid::EAST: dist = ox >= x_ ? ox - x_ : -1; break;
      case grid::WEST: dist = ox <= x_ ? x_ - ox : -1; break;
    }
    if (dist < 0) return 0.0;
    if (book_sensors_) return std::max(0.0, 1.0 - dist / 20.0);  // Section 6.2.2
    return std::max(0, 10 - dist);                              // the code's 10 - d
  }
  void write(double* o) const {
    const Room& r = rooms_[static_cast<size_t>(room_)];
    const bool key_visible = r.has_key && !have_key_;
    struct Light { bool visible; int y, x; };
    const Light lights[3] = {{key_visible, key_y_, key_x_},
                             {true, r.lock_y, r.lock_x},
                             {door_open_, r.door_y, r.door_x}};
    size_t i = 0;
    if (book_order_) {
      o[i++] = room_;
      o[i++] = x_;
      o[i++] = y_;
      o[i++] = have_key_ ? 1 : 0;
      o[i++] = door_open_ ? 0 : 1;  // LOCKED
      for (const Light& l : lights)
        for (grid::Dir d : {grid::EAST, grid::WEST, grid::NORTH, grid::SOUTH})
          o[i++] = sense(l.visible, l.y, l.x, d);
    } else {
      o[i++] = y_;
      o[i++] = x_;
      o[i++] = have_key_ ? 1 : 0;
      o[i++] = door_open_ ? 1 : 0;
      o[i++] = room_;
      for (const Light& l : lights)
        for (grid::Dir d : {grid::NORTH, grid::EAST, grid::WEST, grid::SOUTH})
          o[i++] = sense(l.visible, l.y, l.x, d);
    }
  }

  std::vector<Room> rooms_;
  bool rooms_drawn_;
  bool episodic_, book_order_, book_sensors_, stochastic_;
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  int room_ = 0, y_ = 1, x_ = 1;
  int key_y_ = 3, key_x_ = 1;
  bool have_key_ = false, door_open_ = false;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(LightWorld)
