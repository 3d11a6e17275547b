// Conformance suite for environment plugins.
//
//   TEXPLORE_ENV_CONFORMANCE(MyEnvConformance, "my_env", "{size: 5}");
//
// instantiates TESTs MyEnvConformance.SpecSanity, .ObservationsWithinBounds,
// .SameSeedSameTrajectory, .CopyContinuesIdentically, .CopyIsIndependent,
// .ConcurrentCopies, .UnknownParameterRefused, .BadParameterValuesRefused,
// .OutOfRangeActionRefused, .SeedExperiencesWellFormed, .Documented.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {
namespace env {

constexpr uint32_t kSteps = 400;

inline EnvHandle make(const std::string& name, const std::string& yaml, uint64_t seed = 1) {
  if (!require_plugin(TX_KIND_ENV, name)) throw tx::Error(TX_ERR_NOT_FOUND, name + " not loaded");
  return EnvHandle::make(name, yaml, seed);
}

inline std::vector<uint32_t> random_actions(uint32_t num_actions, uint32_t n, uint64_t seed) {
  tx::Rng rng(seed, 5);
  std::vector<uint32_t> a(n);
  for (auto& x : a) x = rng.index(num_actions);
  return a;
}

// Everything an env emits along an action sequence, episodes restarted with
// seeds derived from `seed`, so two runs can be compared value for value.
struct Transcript {
  std::vector<double> values;
  bool operator==(const Transcript& o) const {
    if (values.size() != o.values.size()) return false;
    for (size_t i = 0; i < values.size(); ++i)  // bitwise, so NaN == NaN
      if (!(values[i] == o.values[i]) && !(std::isnan(values[i]) && std::isnan(o.values[i])))
        return false;
    return true;
  }
  // Index of the first differing value, for messages.
  size_t first_difference(const Transcript& o) const {
    size_t i = 0;
    while (i < values.size() && i < o.values.size() && values[i] == o.values[i]) ++i;
    return i;
  }
};

// Steps an env (already reset) through `actions`; `episode` counts resets.
inline Transcript drive(const tx::EnvRef& e, uint32_t num_features,
                        const std::vector<uint32_t>& actions, uint64_t seed, uint64_t& episode) {
  Transcript t;
  std::vector<double> obs(num_features);
  for (uint32_t a : actions) {
    const tx::StepResult r = e.step(a, obs.data());
    t.values.insert(t.values.end(), obs.begin(), obs.end());
    t.values.push_back(r.reward);
    t.values.push_back(r.terminated);
    t.values.push_back(r.truncated);
    if (r.terminated || r.truncated) {
      e.reset(tx::derive_seed(seed, ++episode), obs.data());
      t.values.insert(t.values.end(), obs.begin(), obs.end());
    }
  }
  return t;
}

inline Transcript run_fresh(const tx::EnvRef& e, uint32_t num_features,
                            const std::vector<uint32_t>& actions, uint64_t seed) {
  uint64_t episode = 0;
  std::vector<double> obs(num_features);
  e.reset(tx::derive_seed(seed, episode), obs.data());
  Transcript t;
  t.values = obs;
  Transcript rest = drive(e, num_features, actions, seed, episode);
  t.values.insert(t.values.end(), rest.values.begin(), rest.values.end());
  return t;
}

inline void spec_sanity(const std::string& name, const std::string& yaml) {
  EnvHandle h = make(name, yaml);
  const tx::EnvSpec& s = h.spec;
  const tx_env_spec* c = h.spec_c;
  ASSERT_NE(c, nullptr) << "spec() returned NULL";
  EXPECT_GE(c->struct_size, sizeof(uint32_t)) << "tx_env_spec.struct_size not set";
  EXPECT_FALSE(s.name.empty()) << "the spec has no name";
  EXPECT_GE(s.num_features(), 1u) << "an observation needs at least one feature";
  for (uint32_t i = 0; i < s.num_features(); ++i) {
    const tx::Feature& f = s.features[i];
    EXPECT_FALSE(f.name.empty()) << "feature " << i << " has no name";
    EXPECT_FALSE(std::isnan(f.min) || std::isnan(f.max)) << "feature " << f.name << ": NaN bound";
    EXPECT_LE(f.min, f.max) << "feature " << f.name << ": min > max";
    if (f.is_integer) {
      EXPECT_TRUE(std::isfinite(f.min) && std::isfinite(f.max))
          << "integer feature " << f.name << " needs finite bounds";
      EXPECT_EQ(f.min, std::floor(f.min)) << "integer feature " << f.name << ": fractional min";
      EXPECT_EQ(f.max, std::floor(f.max)) << "integer feature " << f.name << ": fractional max";
    }
  }
  EXPECT_GE(s.num_actions(), 1u) << "an environment needs at least one action";
  for (uint32_t a = 0; a < s.num_actions(); ++a)
    EXPECT_FALSE(s.actions[a].empty()) << "action " << a << " has no name";
  EXPECT_FALSE(std::isnan(s.reward_min) || std::isnan(s.reward_max)) << "NaN reward bound";
  EXPECT_LE(s.reward_min, s.reward_max) << "reward_min > reward_max";
  EXPECT_GT(s.discount, 0.0) << "discount must be in (0, 1]";
  EXPECT_LE(s.discount, 1.0) << "discount must be in (0, 1]";
  EXPECT_GE(s.action_rate_hz, 0.0);
  if (!s.episodic && s.discount == 1.0)
    ADD_FAILURE() << "a continuing task with discount 1 has unbounded returns";
  // The spec is fixed for the object's lifetime, and a copy has the same one.
  tx::EnvRef e(h.object);
  std::vector<double> obs(s.num_features());
  e.reset(3, obs.data());
  e.step(0, obs.data());
  EXPECT_EQ(e.spec_c(), c) << "spec() must return the same pointer for the object's lifetime";
  tx::Object copy = h.object;
  const tx::EnvSpec cs = tx::EnvRef(copy).spec();
  EXPECT_EQ(cs.name, s.name);
  EXPECT_EQ(cs.num_features(), s.num_features());
  EXPECT_EQ(cs.actions, s.actions);
  EXPECT_EQ(cs.reward_min, s.reward_min);
  EXPECT_EQ(cs.reward_max, s.reward_max);
  EXPECT_EQ(cs.discount, s.discount);
  EXPECT_EQ(cs.max_steps, s.max_steps);
}

inline void observations_within_bounds(const std::string& name, const std::string& yaml) {
  EnvHandle h = make(name, yaml);
  const tx::EnvSpec& s = h.spec;
  tx::EnvRef e(h.object);
  const uint32_t nf = s.num_features();
  std::vector<double> obs(nf, std::numeric_limits<double>::quiet_NaN());
  tx::Rng rng(17, 3);
  int failures = 0;
  auto check_obs = [&](const char* when, uint32_t step) {
    for (uint32_t i = 0; i < nf && failures < 10; ++i) {
      const tx::Feature& f = s.features[i];
      const double v = obs[i];
      bool ok = std::isfinite(v);
      if (ok && f.is_integer) ok = v == std::floor(v) && v >= f.min && v <= f.max;
      if (!ok) {
        ++failures;
        ADD_FAILURE() << when << " " << step << ": feature " << f.name << " = " << v
                      << (f.is_integer ? " is not an integer in [" : " is not finite [")
                      << f.min << ", " << f.max << "]";
      }
    }
  };
  uint64_t episode = 0;
  e.reset(tx::derive_seed(17, episode), obs.data());
  check_obs("reset", 0);
  uint32_t in_episode = 0;
  const double slack = 1e-9 * (1.0 + std::fabs(s.reward_min) + std::fabs(s.reward_max));
  for (uint32_t t = 0; t < kSteps && failures < 10; ++t) {
    std::fill(obs.begin(), obs.end(), std::numeric_limits<double>::quiet_NaN());
    const tx::StepResult r = e.step(rng.index(s.num_actions()), obs.data());
    ++in_episode;
    check_obs("step", t);
    if (!std::isfinite(r.reward) || r.reward < s.reward_min - slack ||
        r.reward > s.reward_max + slack) {
      ++failures;
      ADD_FAILURE() << "step " << t << ": reward " << r.reward << " outside the spec's ["
                    << s.reward_min << ", " << s.reward_max << "]";
    }
    if (r.terminated && !s.episodic) {
      ++failures;
      ADD_FAILURE() << "step " << t << ": a continuing task (episodic = 0) terminated";
    }
    if (r.truncated && s.max_steps == 0) {
      ++failures;
      ADD_FAILURE() << "step " << t << ": truncated, but the spec has no step cap (max_steps = 0)";
    }
    if (r.truncated && s.max_steps != 0 && in_episode != s.max_steps) {
      ++failures;
      ADD_FAILURE() << "step " << t << ": truncated after " << in_episode
                    << " steps of the episode, the spec's cap is max_steps = " << s.max_steps;
    }
    if (s.max_steps != 0 && in_episode >= s.max_steps && !(r.terminated || r.truncated)) {
      ++failures;
      ADD_FAILURE() << "step " << t << ": the episode ran " << in_episode
                    << " steps without ending, the spec's cap is max_steps = " << s.max_steps;
    }
    if (r.terminated || r.truncated) {
      e.reset(tx::derive_seed(17, ++episode), obs.data());
      check_obs("reset", t);
      in_episode = 0;
    }
  }
}

inline void same_seed_same_trajectory(const std::string& name, const std::string& yaml) {
  EnvHandle a = make(name, yaml, 11), b = make(name, yaml, 11);
  const uint32_t nf = a.spec.num_features();
  const auto actions = random_actions(a.spec.num_actions(), kSteps, 23);
  const Transcript ta = run_fresh(tx::EnvRef(a.object), nf, actions, 5);
  const Transcript tb = run_fresh(tx::EnvRef(b.object), nf, actions, 5);
  EXPECT_TRUE(ta == tb) << "two instances created with the same seed, reset with the same seed "
                           "and given the same actions diverge at value "
                        << ta.first_difference(tb);
  // A start state is drawn with the reset seed alone.
  std::vector<double> o1(nf), o2(nf);
  tx::EnvRef e(a.object);
  e.reset(99, o1.data());
  for (uint32_t i = 0; i < 10; ++i) {
    const tx::StepResult r = e.step(actions[i], o2.data());
    if (r.terminated || r.truncated) break;
  }
  e.reset(99, o2.data());
  EXPECT_EQ(o1, o2) << "reset(99) twice on one instance gave different start observations";
}

inline void copy_continues_identically(const std::string& name, const std::string& yaml) {
  EnvHandle h = make(name, yaml, 4);
  const uint32_t nf = h.spec.num_features();
  const auto prefix = random_actions(h.spec.num_actions(), 37, 1);
  const auto rest = random_actions(h.spec.num_actions(), kSteps, 2);
  tx::EnvRef e(h.object);
  uint64_t ep_o = 0;
  std::vector<double> obs(nf);
  e.reset(tx::derive_seed(8, ep_o), obs.data());
  drive(e, nf, prefix, 8, ep_o);
  tx::Object copy = h.object;  // mid-episode
  uint64_t ep_c = ep_o;
  const Transcript to = drive(e, nf, rest, 8, ep_o);
  const Transcript tc = drive(tx::EnvRef(copy), nf, rest, 8, ep_c);
  EXPECT_TRUE(to == tc) << "a copy made mid-episode diverges from its original under the same "
                           "actions at value "
                        << to.first_difference(tc);
}

inline void copy_is_independent(const std::string& name, const std::string& yaml) {
  EnvHandle h = make(name, yaml, 4);
  const uint32_t nf = h.spec.num_features();
  const uint32_t na = h.spec.num_actions();
  tx::EnvRef e(h.object);
  uint64_t ep = 0;
  std::vector<double> obs(nf);
  e.reset(tx::derive_seed(9, ep), obs.data());
  drive(e, nf, random_actions(na, 20, 3), 9, ep);
  tx::Object reference = h.object;
  {
    tx::Object scratch = h.object;
    uint64_t ep_s = ep;
    tx::EnvRef s(scratch);
    drive(s, nf, random_actions(na, kSteps, 4), 9, ep_s);  // mutate the copy...
    s.reset(12345, obs.data());
    drive(s, nf, random_actions(na, 50, 5), 10, ep_s);
  }  // ...and destroy it
  const auto rest = random_actions(na, 100, 6);
  uint64_t ep_r = ep;
  const Transcript to = drive(e, nf, rest, 9, ep);
  const Transcript tr = drive(tx::EnvRef(reference), nf, rest, 9, ep_r);
  EXPECT_TRUE(to == tr) << "stepping and destroying a copy changed its original (diverges at "
                           "value "
                        << to.first_difference(tr) << ")";
  // And the other way: stepping the original leaves a copy alone.
  tx::Object copy = h.object;
  tx::Object copy_reference = h.object;
  drive(e, nf, random_actions(na, 60, 7), 9, ep);
  uint64_t ep_c = 0, ep_cr = 0;
  const Transcript tc = drive(tx::EnvRef(copy), nf, rest, 9, ep_c);
  const Transcript tcr = drive(tx::EnvRef(copy_reference), nf, rest, 9, ep_cr);
  EXPECT_TRUE(tc == tcr) << "stepping the original changed its copy";
}

// spec() and copy() are [const]: several threads may call them at once.
inline void concurrent_copies(const std::string& name, const std::string& yaml) {
  EnvHandle h = make(name, yaml, 6);
  const uint32_t nf = h.spec.num_features();
  const uint32_t na = h.spec.num_actions();
  tx::EnvRef e(h.object);
  uint64_t ep = 0;
  std::vector<double> obs(nf);
  e.reset(tx::derive_seed(13, ep), obs.data());
  drive(e, nf, random_actions(na, 15, 8), 13, ep);
  const auto rest = random_actions(na, 120, 9);
  Transcript reference;
  {
    tx::Object c = h.object;
    uint64_t ep_c = ep;
    reference = drive(tx::EnvRef(c), nf, rest, 13, ep_c);
  }
  std::vector<Transcript> got(kThreads);
  std::vector<std::string> names(kThreads);
  const tx::Object& original = h.object;
  run_concurrently([&](int t) {
    for (int rep = 0; rep < 3; ++rep) {
      names[t] = tx::EnvRef(original).spec().name;
      tx::Object c = original;  // tx_host.copy_object -> vtable copy, [const] on the source
      uint64_t ep_c = ep;
      got[t] = drive(tx::EnvRef(c), nf, rest, 13, ep_c);
    }
  });
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(names[t], h.spec.name);
    EXPECT_TRUE(got[t] == reference) << "a copy made concurrently (thread " << t
                                     << ") diverges at value " << got[t].first_difference(reference);
  }
}

inline void out_of_range_action_refused(const std::string& name, const std::string& yaml) {
  EnvHandle h = make(name, yaml, 2);
  const uint32_t nf = h.spec.num_features();
  const uint32_t na = h.spec.num_actions();
  tx::EnvRef e(h.object);
  uint64_t ep = 0;
  std::vector<double> obs(nf);
  e.reset(tx::derive_seed(21, ep), obs.data());
  drive(e, nf, random_actions(na, 5, 10), 21, ep);
  tx::Object reference = h.object;
  for (uint32_t bad : {na, na + 1, 0xFFFFFFFFu}) {
    expect_refused([&] { e.step(bad, obs.data()); }, TX_ERR_INVALID_ARGUMENT, "action",
                   "step(" + std::to_string(bad) + ") with " + std::to_string(na) + " actions");
  }
  // A refused step changes nothing.
  const auto rest = random_actions(na, 60, 11);
  uint64_t ep_r = ep;
  const Transcript to = drive(e, nf, rest, 21, ep);
  const Transcript tr = drive(tx::EnvRef(reference), nf, rest, 21, ep_r);
  EXPECT_TRUE(to == tr) << "a refused step changed the environment";
}

inline void seed_experiences_well_formed(const std::string& name, const std::string& yaml) {
  EnvHandle h = make(name, yaml, 2);
  const tx::EnvSpec& s = h.spec;
  tx::EnvRef e(h.object);
  std::vector<double> obs(s.num_features());
  e.reset(1, obs.data());
  const auto seeds = e.seed_experiences(s.num_features());
  for (size_t i = 0; i < seeds.size(); ++i) {
    const tx::Experience& x = seeds[i];
    EXPECT_LT(x.action, s.num_actions()) << "seed experience " << i;
    EXPECT_TRUE(finite_all(x.state.data(), x.state.size())) << "seed experience " << i;
    EXPECT_TRUE(finite_all(x.next_state.data(), x.next_state.size())) << "seed experience " << i;
    EXPECT_TRUE(std::isfinite(x.reward)) << "seed experience " << i;
    if (x.terminal) {
      EXPECT_TRUE(s.episodic) << "seed experience " << i << " of a continuing task is terminal";
    }
  }
  // Asking again gives the same experiences (the array is only valid until the
  // next call, which the SDK's EnvRef already copied out of).
  const auto again = e.seed_experiences(s.num_features());
  ASSERT_EQ(again.size(), seeds.size());
  for (size_t i = 0; i < seeds.size(); ++i) {
    EXPECT_EQ(again[i].state, seeds[i].state);
    EXPECT_EQ(again[i].action, seeds[i].action);
  }
}

inline Recipe recipe(const std::string& name, const std::string& yaml) {
  Recipe r;
  r.name = name;
  r.params_yaml = yaml;
  return r;
}

}  // namespace env
}  // namespace conformance
}  // namespace texplore

#define TEXPLORE_ENV_CONFORMANCE(SUITE, NAME, PARAMS)                                          \
  TEST(SUITE, SpecSanity) { ::texplore::conformance::env::spec_sanity(NAME, PARAMS); }         \
  TEST(SUITE, ObservationsWithinBounds) {                                                      \
    ::texplore::conformance::env::observations_within_bounds(NAME, PARAMS);                    \
  }                                                                                            \
  TEST(SUITE, SameSeedSameTrajectory) {                                                        \
    ::texplore::conformance::env::same_seed_same_trajectory(NAME, PARAMS);                     \
  }                                                                                            \
  TEST(SUITE, CopyContinuesIdentically) {                                                      \
    ::texplore::conformance::env::copy_continues_identically(NAME, PARAMS);                    \
  }                                                                                            \
  TEST(SUITE, CopyIsIndependent) {                                                             \
    ::texplore::conformance::env::copy_is_independent(NAME, PARAMS);                           \
  }                                                                                            \
  TEST(SUITE, ConcurrentCopies) { ::texplore::conformance::env::concurrent_copies(NAME, PARAMS); } \
  TEST(SUITE, UnknownParameterRefused) {                                                       \
    ::texplore::conformance::check_unknown_key_refused(                                        \
        TX_KIND_ENV, ::texplore::conformance::env::recipe(NAME, PARAMS));                      \
  }                                                                                            \
  TEST(SUITE, BadParameterValuesRefused) {                                                     \
    ::texplore::conformance::check_bad_values_refused(                                         \
        TX_KIND_ENV, ::texplore::conformance::env::recipe(NAME, PARAMS));                      \
  }                                                                                            \
  TEST(SUITE, OutOfRangeActionRefused) {                                                       \
    ::texplore::conformance::env::out_of_range_action_refused(NAME, PARAMS);                   \
  }                                                                                            \
  TEST(SUITE, SeedExperiencesWellFormed) {                                                     \
    ::texplore::conformance::env::seed_experiences_well_formed(NAME, PARAMS);                  \
  }                                                                                            \
  TEST(SUITE, Documented) { ::texplore::conformance::check_documented(TX_KIND_ENV, NAME); }     \
  static_assert(true, "")
