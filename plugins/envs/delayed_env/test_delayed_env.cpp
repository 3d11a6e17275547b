// delayed_env through the real ABI: the wrapped env executes each action
// action_delay steps late (the reset's placeholders first), the agent sees
// the state of observation_delay steps before, seeds carry their action as
// history, and a fill action the env does not have is refused.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"

namespace {

tx::Object make(texplore::Runtime& rt, const std::string& kind, const std::string& yaml) {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  return rt.create(TX_KIND_ENV, kind, req);
}

const char* kGrid = "{name: two_rooms, params: {stochastic: false, start: [1, 8]}}";

// The raw env driven with the delayed action sequence (fill actions first)
// gives, step for step, what the wrapper gives for the undelayed one.
TEST(DelayedEnv, ExecutesEachActionLateAndShowsOldObservations) {
  texplore::Runtime rt;
  for (uint32_t d : {0u, 1u, 3u})
    for (uint32_t o : {0u, 2u}) {
      tx::Object wrapped = make(rt, "delayed_env", std::string("{env: ") + kGrid + ", action_delay: " +
                                                      std::to_string(d) + ", observation_delay: " +
                                                      std::to_string(o) + ", fill_action: 1}");
      tx::Object raw = make(rt, "two_rooms", "{stochastic: false, start: [1, 8]}");
      tx::EnvRef w(wrapped), r(raw);
      EXPECT_EQ(w.spec().name, "delayed(two_rooms)");
      std::vector<double> x(2), y(2);
      w.reset(4, x.data());
      r.reset(4, y.data());
      std::vector<std::vector<double>> states = {y};
      const std::vector<uint32_t> actions = {2, 2, 3, 0, 0, 3, 3, 1, 2, 0, 3, 3};
      for (size_t t = 0; t < actions.size(); ++t) {
        const uint32_t executed = t < d ? 1u : actions[t - d];
        const tx::StepResult a = w.step(actions[t], x.data());
        const tx::StepResult b = r.step(executed, y.data());
        states.push_back(y);
        EXPECT_EQ(a.reward, b.reward) << "d " << d << " step " << t;
        EXPECT_EQ(a.terminated, b.terminated);
        const std::vector<double>& shown = states[states.size() - 1 > o ? states.size() - 1 - o : 0];
        ASSERT_EQ(x, shown) << "d " << d << ", o " << o << ", step " << t;
        if (b.terminated) break;
      }
    }
}

TEST(DelayedEnv, SeedsCarryTheirActionAsHistory) {
  texplore::Runtime rt;
  tx::Object env = make(rt, "delayed_env", "{env: mountain_car, action_delay: 2}");
  const auto seeds = tx::EnvRef(env).seed_experiences(tx::EnvRef(env).spec().num_features());
  ASSERT_FALSE(seeds.empty());
  for (const auto& e : seeds) EXPECT_EQ(e.history, std::vector<uint32_t>(2, e.action));
  tx::Object lagging = make(rt, "delayed_env", "{env: mountain_car, action_delay: 2, observation_delay: 1}");
  EXPECT_TRUE(tx::EnvRef(lagging).seed_experiences(tx::EnvRef(lagging).spec().num_features()).empty());
}

TEST(DelayedEnv, AFillActionTheEnvDoesNotHaveIsRefused) {
  texplore::Runtime rt;
  try {
    make(rt, "delayed_env", "{env: two_rooms, fill_action: 4}");
    FAIL() << "accepted";
  } catch (const tx::Error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("fill_action"), std::string::npos) << w;
    EXPECT_NE(w.find("4 actions"), std::string::npos) << w;
  }
}

}  // namespace

TEXPLORE_ENV_CONFORMANCE(DelayedEnvConformance, "delayed_env", "{env: mountain_car, action_delay: 2}");
TEXPLORE_ENV_CONFORMANCE(DelayedEnvObservationConformance, "delayed_env",
                         "{env: two_rooms, action_delay: 1, observation_delay: 2}");
