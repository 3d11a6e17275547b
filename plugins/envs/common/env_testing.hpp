// Test-only helpers for the env plugin tests (NOT for plugin code: it
// includes the core runtime). Loads an env through texplore::Runtime and the
// real ABI, exactly as the host does.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <memory>
#include <string>
#include <vector>

#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace txenv_test {

inline texplore::Runtime& runtime() {
  static texplore::Runtime rt;
  return rt;
}

struct Env {
  tx::Object obj;
  tx::EnvRef ref;
  tx::EnvSpec spec;
  std::vector<double> obs;

  Env(const std::string& name, const std::string& yaml = "{}", uint64_t seed = 1) {
    texplore::CreateRequest req;
    req.params_yaml = yaml;
    req.seed = seed;
    obj = runtime().create(TX_KIND_ENV, name, req);
    ref = tx::EnvRef(obj);
    spec = ref.spec();
    obs.assign(spec.num_features(), 0.0);
  }
  const std::vector<double>& reset(uint64_t seed) {
    ref.reset(seed, obs.data());
    return obs;
  }
  tx::StepResult step(uint32_t a) { return ref.step(a, obs.data()); }
  size_t feature(const std::string& name) const {
    for (size_t i = 0; i < spec.features.size(); ++i)
      if (spec.features[i].name == name) return i;
    ADD_FAILURE() << "no feature " << name;
    return 0;
  }
  uint32_t action(const std::string& name) const {
    for (uint32_t i = 0; i < spec.num_actions(); ++i)
      if (spec.actions[i] == name) return i;
    ADD_FAILURE() << "no action " << name;
    return 0;
  }
  double f(const std::string& name) const { return obs[feature(name)]; }
  std::vector<tx::Experience> seeds() const { return ref.seed_experiences(spec.num_features()); }
};

// Creating `name` with `yaml` must fail with a parameter error naming `key`.
inline void expect_refused(const std::string& name, const std::string& yaml,
                           const std::string& key) {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  try {
    tx::Object o = runtime().create(TX_KIND_ENV, name, req);
    ADD_FAILURE() << name << " accepted " << yaml;
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos)
        << "message does not name '" << key << "': " << e.what();
  }
}

// Equal features (names, bounds, integrality) and actions.
inline void expect_same_spec(const Env& a, const Env& b) {
  ASSERT_EQ(a.spec.features.size(), b.spec.features.size());
  for (size_t i = 0; i < a.spec.features.size(); ++i) {
    const tx::Feature &fa = a.spec.features[i], &fb = b.spec.features[i];
    EXPECT_EQ(fa.name, fb.name);
    EXPECT_EQ(fa.min, fb.min) << fa.name;
    EXPECT_EQ(fa.max, fb.max) << fa.name;
    EXPECT_EQ(fa.is_integer, fb.is_integer) << fa.name;
  }
  EXPECT_EQ(a.spec.actions, b.spec.actions);
}

// Two envs that should be the same world (e.g. a default layout and the
// same layout drawn by parameters): equal observations, rewards and episode
// ends under the same random actions over many episodes, each reset with
// the same seed. Returns the episodes that reached a terminal state.
inline int expect_same_world(Env& a, Env& b, uint64_t seed, int steps) {
  tx::Rng pick(seed, 7);
  a.reset(seed);
  b.reset(seed);
  int terminals = 0;
  for (int t = 0; t < steps; ++t) {
    const uint32_t act = pick.index(a.spec.num_actions());
    const tx::StepResult ra = a.step(act), rb = b.step(act);
    EXPECT_EQ(a.obs, b.obs) << "step " << t;
    EXPECT_EQ(ra.reward, rb.reward) << "step " << t;
    EXPECT_EQ(ra.terminated, rb.terminated) << "step " << t;
    if (a.obs != b.obs || ra.terminated != rb.terminated) return terminals;
    if (ra.terminated || ra.truncated) {
      terminals += ra.terminated;
      a.reset(seed + 1 + static_cast<uint64_t>(t));
      b.reset(seed + 1 + static_cast<uint64_t>(t));
    }
  }
  return terminals;
}

}  // namespace txenv_test

namespace txenv_test {

// Outcome counts of grid moves in the frame of the intended move:
// key (along, across) with along = displacement . intended and across =
// displacement . perp, perp = (dc, dr) for an intended (dr, dc).
struct MoveStats {
  long n = 0;
  std::map<std::pair<int, int>, long> counts;
  double p(int along, int across) const {
    auto it = counts.find({along, across});
    return n == 0 || it == counts.end() ? 0.0 : static_cast<double>(it->second) / n;
  }
};

// Runs `steps` uniformly random actions among `moves` (action index -> (dr,
// dc) in observation coordinates), resetting on episode end, and records the
// outcome of every step taken from a cell where `counts(r, c)` holds.
template <class Pred>
MoveStats move_stats(Env& e, size_t f_row, size_t f_col,
                     const std::vector<std::pair<uint32_t, std::pair<int, int>>>& moves,
                     long steps, Pred counts, uint64_t seed) {
  MoveStats st;
  tx::Rng pick(seed, 99);
  uint64_t episode = seed * 1000;
  e.reset(episode++);
  for (long i = 0; i < steps; ++i) {
    const auto& m = moves[pick.index(static_cast<uint32_t>(moves.size()))];
    const int r0 = static_cast<int>(e.obs[f_row]), c0 = static_cast<int>(e.obs[f_col]);
    const tx::StepResult res = e.step(m.first);
    const int dr = static_cast<int>(e.obs[f_row]) - r0, dc = static_cast<int>(e.obs[f_col]) - c0;
    if (counts(r0, c0)) {
      const int ir = m.second.first, ic = m.second.second;
      const int along = dr * ir + dc * ic, across = dr * ic + dc * ir;
      ++st.n;
      ++st.counts[{along, across}];
    }
    if (res.terminated || res.truncated) e.reset(episode++);
  }
  return st;
}

// Two copies continue identically: Object copy goes through the plugin's
// clone(), which must carry the RNG state.
inline void expect_copy_continues_identically(Env& e, uint64_t seed, int warmup, int steps) {
  e.reset(seed);
  tx::Rng pick(seed, 7);
  for (int i = 0; i < warmup; ++i) {
    const tx::StepResult r = e.step(pick.index(e.spec.num_actions()));
    if (r.terminated || r.truncated) e.reset(seed + 1000 + i);
  }
  tx::Object copy = e.obj;
  tx::EnvRef cref(copy);
  std::vector<double> cobs(e.obs.size());
  for (int i = 0; i < steps; ++i) {
    const uint32_t a = pick.index(e.spec.num_actions());
    const tx::StepResult r1 = e.step(a);
    const tx::StepResult r2 = cref.step(a, cobs.data());
    ASSERT_EQ(r1.reward, r2.reward) << "step " << i;
    ASSERT_EQ(r1.terminated, r2.terminated);
    ASSERT_EQ(r1.truncated, r2.truncated);
    ASSERT_EQ(e.obs, cobs) << "step " << i;
    if (r1.terminated || r1.truncated) {
      e.reset(seed + 5000 + i);
      cref.reset(seed + 5000 + i, cobs.data());
      ASSERT_EQ(e.obs, cobs);
    }
  }
}

// Equal seeds give equal trajectories under equal actions.
// Unless same_object_seed, the two objects get different creation seeds, so
// the episode must depend on the reset seed alone.
inline void expect_reset_deterministic(const std::string& name, const std::string& yaml,
                                       uint64_t seed, int steps, bool same_object_seed = false) {
  Env a(name, yaml, 3), b(name, yaml, same_object_seed ? 3 : 4);
  a.reset(seed);
  b.reset(seed);
  ASSERT_EQ(a.obs, b.obs);
  tx::Rng pick(seed, 5);
  for (int i = 0; i < steps; ++i) {
    const uint32_t act = pick.index(a.spec.num_actions());
    const tx::StepResult r1 = a.step(act), r2 = b.step(act);
    ASSERT_EQ(r1.reward, r2.reward);
    ASSERT_EQ(a.obs, b.obs);
    ASSERT_EQ(r1.terminated, r2.terminated);
    if (r1.terminated || r1.truncated) break;
  }
}

}  // namespace txenv_test
