// Penalty Kick (book Section 6.1.2, Table 6.2 / B.9): the book's task ran in
// Webots and on a real Nao, neither of which is available; this is the
// kinematic surrogate of docs/domains/penalty_kick.md [CHOICE], which keeps the
// task's structure (a haystack: few scoring state-actions, falls next to the
// hard ones) and its stated sizes.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "texplore/sdk.hpp"

namespace {

constexpr int kXBins = 80;          // 160-pixel image, 2-pixel bins
constexpr int kFootMaxMm = 52;      // f in {0, 4, ..., 52}: 14 values
constexpr int kFootStepMm = 4;
constexpr int kFootStartMm = 12;
// Ball offsets that occur: [0, 34] and [74, 130] mm left of the mark.
constexpr double kNearLo = 0, kNearHi = 34, kFarLo = 74, kFarHi = 130;

enum Act { MOVE_IN = 0, MOVE_OUT = 1, KICK = 2 };

class PenaltyKick : public tx::Env {
 public:
  explicit PenaltyKick(const tx::Context& ctx)
      : fixed_ball_(ctx.params().get_real("ball_offset_mm")),
        clock_(tx::read_max_steps(ctx.params())) {
    if (fixed_ball_ >= 0 && !reachable(fixed_ball_))
      ctx.params().fail("ball_offset_mm",
                        "the ball is only ever placed 0-34 mm or 74-130 mm left of the mark");
    double obs[2];
    reset(ctx.seed(), obs);
  }

  static tx::Info info() {
    return {
        "penalty_kick", "1.0.0",
        "Penalty Kick of the book's Section 6.1.2 (Table B.9) as a kinematic SURROGATE "
        "[CHOICE]: the book's Webots/Nao simulator is not available. Each episode is one "
        "kick attempt; the ball's lateral offset b is drawn uniformly (by length) from 0-34 mm "
        "or 74-130 mm left of the mark (offsets in between cannot be scored from). State: X = "
        "floor(round(20 + 0.9 b) / 2), the ball's image column in 2-pixel bins of a 160-pixel "
        "image (0..79), and FOOT-SHIFT = f / 4, the free foot's shift in 4-mm bins (f in 0..52 "
        "mm, 14 bins); 80 x 14 = 1,120 states as in the book. Start f = 12 mm. Actions "
        "MOVE-IN, MOVE-OUT (-1, f -+ 4 mm; at the limits f = 0 / 52 the robot falls: -20, "
        "terminal) and KICK: +20 and terminal when it scores, i.e. (0 <= b <= 34 and 8 <= f <= "
        "16) or (74 <= b <= 130 and f = 4 floor((b - 74) / 4.4)), else -2 and terminal. No "
        "noise, no seeds, cap 1000, discount 0.99 (not stated). The uniform-by-length ball draw "
        "is this plugin's own [CHOICE]; ball_offset_mm fixes b (30 for the book's physical-"
        "robot replay).",
        {
            tx::param::real("ball_offset_mm", "-1",
                            "Fixed ball offset b in mm left of the mark (must lie in 0-34 or "
                            "74-130); -1 = draw it every episode. The book's physical-robot "
                            "replay used 30.")
                .range(-1, 130),
            tx::max_steps_param("1000", "Episode cap in steps; reaching it truncates. 0 = no cap."),
        }};
  }

  tx::EnvSpec spec() const override {
    tx::EnvSpec s = tx::episodic_spec(clock_);
    s.features = {{"X", 0, kXBins - 1, true}, {"FOOT-SHIFT", 0, kFootMaxMm / kFootStepMm, true}};
    s.actions = {"MOVE-IN", "MOVE-OUT", "KICK"};
    s.reward_min = -20;
    s.reward_max = 20;
    s.discount = 0.99;
    return s;
  }

  void reset(uint64_t seed, double* observation) override {
    rng_ = tx::Rng(seed);
    if (fixed_ball_ >= 0) {
      ball_ = fixed_ball_;
    } else {
      const double near = kNearHi - kNearLo, far = kFarHi - kFarLo;
      const double u = rng_.uniform(0, near + far);
      ball_ = u < near ? kNearLo + u : kFarLo + (u - near);
    }
    foot_ = kFootStartMm;
    clock_.start();
    write(observation);
  }

  tx::StepResult step(uint32_t action, double* observation) override {
    clock_.check_can_step("penalty_kick");
    tx::StepResult r;
    if (action == KICK) {
      r.terminated = true;
      r.reward = scores() ? 20 : -2;
    } else if ((action == MOVE_IN && foot_ == 0) || (action == MOVE_OUT && foot_ == kFootMaxMm)) {
      r.terminated = true;  // shifted too far: the robot falls
      r.reward = -20;
    } else {
      foot_ += action == MOVE_OUT ? kFootStepMm : -kFootStepMm;
      r.reward = -1;
    }
    clock_.count(r);
    write(observation);
    return r;
  }

  static bool reachable(double b) {
    return (b >= kNearLo && b <= kNearHi) || (b >= kFarLo && b <= kFarHi);
  }

 private:
  bool scores() const {
    if (ball_ >= kNearLo && ball_ <= kNearHi) return foot_ >= 8 && foot_ <= 16;
    if (ball_ >= kFarLo && ball_ <= kFarHi)
      return foot_ == kFootStepMm * static_cast<int>(std::floor((ball_ - kFarLo) / 4.4));
    return false;
  }
  void write(double* o) const {
    const double x_px = std::round(20 + 0.9 * ball_);
    o[0] = std::floor(x_px / 2);
    o[1] = foot_ / kFootStepMm;
  }

  double fixed_ball_;
  tx::EpisodeClock clock_;
  tx::Rng rng_;
  double ball_ = 0;
  int foot_ = kFootStartMm;
};

}  // namespace

TEXPLORE_EXPORT_PLUGINS(PenaltyKick)
