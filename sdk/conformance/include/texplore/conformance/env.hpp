// Conformance checks for environment plugins (see checks.hpp for the list,
// gtest.hpp for TEXPLORE_ENV_CONFORMANCE).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {
namespace env {

constexpr uint32_t kSteps = 400;

inline EnvHandle make(Report& report, const Subject& s, uint64_t seed = 1) {
  require_plugin(report, TX_KIND_ENV, s.name);
  return EnvHandle::make(s.name, s.params, seed);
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
      if (!(values[i] == o.values[i]) && !(std::isnan(values[i]) && std::isnan(o.values[i]))) return false;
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
inline Transcript drive(const tx::EnvRef& e, uint32_t num_features, const std::vector<uint32_t>& actions,
                        uint64_t seed, uint64_t& episode) {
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

inline Transcript run_fresh(const tx::EnvRef& e, uint32_t num_features, const std::vector<uint32_t>& actions,
                            uint64_t seed) {
  uint64_t episode = 0;
  std::vector<double> obs(num_features);
  e.reset(tx::derive_seed(seed, episode), obs.data());
  Transcript t;
  t.values = obs;
  Transcript rest = drive(e, num_features, actions, seed, episode);
  t.values.insert(t.values.end(), rest.values.begin(), rest.values.end());
  return t;
}

inline void spec_sanity(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject);
  const tx::EnvSpec& s = h.spec;
  const tx_env_spec* c = h.spec_c;
  TEXPLORE_REQUIRE(report, c != nullptr) << "spec() returned NULL";
  TEXPLORE_EXPECT_CMP(report, c->struct_size, >=, sizeof(uint32_t)) << "tx_env_spec.struct_size not set";
  TEXPLORE_EXPECT(report, !s.name.empty()) << "the spec has no name";
  TEXPLORE_EXPECT_CMP(report, s.num_features(), >=, 1u) << "an observation needs at least one feature";
  for (uint32_t i = 0; i < s.num_features(); ++i) {
    const tx::Feature& f = s.features[i];
    TEXPLORE_EXPECT(report, !f.name.empty()) << "feature " << i << " has no name";
    TEXPLORE_EXPECT(report, !(std::isnan(f.min) || std::isnan(f.max))) << "feature " << f.name << ": NaN bound";
    TEXPLORE_EXPECT_CMP(report, f.min, <=, f.max) << "feature " << f.name << ": min > max";
    if (f.is_integer) {
      TEXPLORE_EXPECT(report, std::isfinite(f.min) && std::isfinite(f.max))
          << "integer feature " << f.name << " needs finite bounds";
      TEXPLORE_EXPECT_CMP(report, f.min, ==, std::floor(f.min)) << "integer feature " << f.name << ": fractional min";
      TEXPLORE_EXPECT_CMP(report, f.max, ==, std::floor(f.max)) << "integer feature " << f.name << ": fractional max";
    }
  }
  TEXPLORE_EXPECT_CMP(report, s.num_actions(), >=, 1u) << "an environment needs at least one action";
  for (uint32_t a = 0; a < s.num_actions(); ++a)
    TEXPLORE_EXPECT(report, !s.actions[a].empty()) << "action " << a << " has no name";
  TEXPLORE_EXPECT(report, !(std::isnan(s.reward_min) || std::isnan(s.reward_max))) << "NaN reward bound";
  TEXPLORE_EXPECT_CMP(report, s.reward_min, <=, s.reward_max) << "reward_min > reward_max";
  TEXPLORE_EXPECT_CMP(report, s.discount, >, 0.0) << "discount must be in (0, 1]";
  TEXPLORE_EXPECT_CMP(report, s.discount, <=, 1.0) << "discount must be in (0, 1]";
  TEXPLORE_EXPECT_CMP(report, s.action_rate_hz, >=, 0.0) << "a negative action rate";
  TEXPLORE_EXPECT(report, s.episodic || s.discount != 1.0) << "a continuing task with discount 1 has unbounded returns";
  // The spec is fixed for the object's lifetime, and a copy has the same one.
  tx::EnvRef e(h.object);
  std::vector<double> obs(s.num_features());
  e.reset(3, obs.data());
  e.step(0, obs.data());
  TEXPLORE_EXPECT(report, e.spec_c() == c) << "spec() must return the same pointer for the object's lifetime";
  tx::Object copy = h.object;
  const tx::EnvSpec cs = tx::EnvRef(copy).spec();
  TEXPLORE_EXPECT_CMP(report, cs.name, ==, s.name) << "the copy's spec differs";
  TEXPLORE_EXPECT_CMP(report, cs.num_features(), ==, s.num_features()) << "the copy's spec differs";
  TEXPLORE_EXPECT(report, cs.actions == s.actions) << "the copy's spec has other actions";
  TEXPLORE_EXPECT_CMP(report, cs.reward_min, ==, s.reward_min) << "the copy's spec differs";
  TEXPLORE_EXPECT_CMP(report, cs.reward_max, ==, s.reward_max) << "the copy's spec differs";
  TEXPLORE_EXPECT_CMP(report, cs.discount, ==, s.discount) << "the copy's spec differs";
  TEXPLORE_EXPECT_CMP(report, cs.max_steps, ==, s.max_steps) << "the copy's spec differs";
}

inline void observations_within_bounds(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject);
  const tx::EnvSpec& s = h.spec;
  tx::EnvRef e(h.object);
  const uint32_t nf = s.num_features();
  const uint32_t steps = subject.workload.count(kSteps, 100);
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
        TEXPLORE_FAIL(report) << when << " " << step << ": feature " << f.name << " = " << v
                              << (f.is_integer ? " is not an integer in [" : " is not finite [") << f.min << ", "
                              << f.max << "]";
      }
    }
  };
  uint64_t episode = 0;
  e.reset(tx::derive_seed(17, episode), obs.data());
  check_obs("reset", 0);
  uint32_t in_episode = 0;
  const double slack = 1e-9 * (1.0 + std::fabs(s.reward_min) + std::fabs(s.reward_max));
  for (uint32_t t = 0; t < steps && failures < 10; ++t) {
    std::fill(obs.begin(), obs.end(), std::numeric_limits<double>::quiet_NaN());
    const tx::StepResult r = e.step(rng.index(s.num_actions()), obs.data());
    ++in_episode;
    check_obs("step", t);
    if (!std::isfinite(r.reward) || r.reward < s.reward_min - slack || r.reward > s.reward_max + slack) {
      ++failures;
      TEXPLORE_FAIL(report) << "step " << t << ": reward " << r.reward << " outside the spec's [" << s.reward_min
                            << ", " << s.reward_max << "]";
    }
    if (r.terminated && !s.episodic) {
      ++failures;
      TEXPLORE_FAIL(report) << "step " << t << ": a continuing task (episodic = 0) terminated";
    }
    if (r.truncated && s.max_steps == 0) {
      ++failures;
      TEXPLORE_FAIL(report) << "step " << t << ": truncated, but the spec has no step cap (max_steps = 0)";
    }
    if (r.truncated && s.max_steps != 0 && in_episode != s.max_steps) {
      ++failures;
      TEXPLORE_FAIL(report) << "step " << t << ": truncated after " << in_episode
                            << " steps of the episode, the spec's cap is max_steps = " << s.max_steps;
    }
    if (s.max_steps != 0 && in_episode >= s.max_steps && !(r.terminated || r.truncated)) {
      ++failures;
      TEXPLORE_FAIL(report) << "step " << t << ": the episode ran " << in_episode
                            << " steps without ending, the spec's cap is max_steps = " << s.max_steps;
    }
    if (r.terminated || r.truncated) {
      e.reset(tx::derive_seed(17, ++episode), obs.data());
      check_obs("reset", t);
      in_episode = 0;
    }
  }
}

inline void same_seed_same_trajectory(Report& report, const Subject& subject) {
  EnvHandle a = make(report, subject, 11), b = make(report, subject, 11);
  const uint32_t nf = a.spec.num_features();
  const auto actions = random_actions(a.spec.num_actions(), subject.workload.count(kSteps, 50), 23);
  const Transcript ta = run_fresh(tx::EnvRef(a.object), nf, actions, 5);
  const Transcript tb = run_fresh(tx::EnvRef(b.object), nf, actions, 5);
  TEXPLORE_EXPECT(report, ta == tb) << "two instances created with the same seed, reset with the same seed and "
                                       "given the same actions diverge at value "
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
  TEXPLORE_EXPECT(report, o1 == o2) << "reset(99) twice on one instance gave different start observations";
}

inline void copy_continues_identically(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject, 4);
  const uint32_t nf = h.spec.num_features();
  const auto prefix = random_actions(h.spec.num_actions(), 37, 1);
  const auto rest = random_actions(h.spec.num_actions(), subject.workload.count(kSteps, 50), 2);
  tx::EnvRef e(h.object);
  uint64_t ep_o = 0;
  std::vector<double> obs(nf);
  e.reset(tx::derive_seed(8, ep_o), obs.data());
  drive(e, nf, prefix, 8, ep_o);
  tx::Object copy = h.object;  // mid-episode
  uint64_t ep_c = ep_o;
  const Transcript to = drive(e, nf, rest, 8, ep_o);
  const Transcript tc = drive(tx::EnvRef(copy), nf, rest, 8, ep_c);
  TEXPLORE_EXPECT(report, to == tc) << "a copy made mid-episode diverges from its original under the same actions "
                                       "at value "
                                    << to.first_difference(tc);
}

inline void copy_is_independent(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject, 4);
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
    drive(s, nf, random_actions(na, subject.workload.count(kSteps, 50), 4), 9, ep_s);  // mutate the copy...
    s.reset(12345, obs.data());
    drive(s, nf, random_actions(na, 50, 5), 10, ep_s);
  }  // ...and destroy it
  const auto rest = random_actions(na, 100, 6);
  uint64_t ep_r = ep;
  const Transcript to = drive(e, nf, rest, 9, ep);
  const Transcript tr = drive(tx::EnvRef(reference), nf, rest, 9, ep_r);
  TEXPLORE_EXPECT(report, to == tr) << "stepping and destroying a copy changed its original (diverges at value "
                                    << to.first_difference(tr) << ")";
  // And the other way: stepping the original leaves a copy alone.
  tx::Object copy = h.object;
  tx::Object copy_reference = h.object;
  drive(e, nf, random_actions(na, 60, 7), 9, ep);
  uint64_t ep_c = 0, ep_cr = 0;
  const Transcript tc = drive(tx::EnvRef(copy), nf, rest, 9, ep_c);
  const Transcript tcr = drive(tx::EnvRef(copy_reference), nf, rest, 9, ep_cr);
  TEXPLORE_EXPECT(report, tc == tcr) << "stepping the original changed its copy";
}

// spec() and copy() are [const]: several threads may call them at once.
inline void concurrent_copies(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject, 6);
  const uint32_t nf = h.spec.num_features();
  const uint32_t na = h.spec.num_actions();
  const int threads = subject.workload.threads;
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
  std::vector<Transcript> got(static_cast<size_t>(threads));
  std::vector<std::string> names(static_cast<size_t>(threads)), errors(static_cast<size_t>(threads));
  const tx::Object& original = h.object;
  run_concurrently(threads, [&](int t) {
    try {
      for (int rep = 0; rep < 3; ++rep) {
        names[t] = tx::EnvRef(original).spec().name;
        tx::Object c = original;  // tx_host.copy_object -> vtable copy, [const] on the source
        uint64_t ep_c = ep;
        got[t] = drive(tx::EnvRef(c), nf, rest, 13, ep_c);
      }
    } catch (const std::exception& x) {
      errors[t] = x.what();
    }
  });
  for (size_t t = 0; t < got.size(); ++t) {
    TEXPLORE_EXPECT(report, errors[t].empty()) << "thread " << t << ": " << errors[t];
    TEXPLORE_EXPECT_CMP(report, names[t], ==, h.spec.name) << "thread " << t << " read another spec name";
    TEXPLORE_EXPECT(report, got[t] == reference)
        << "a copy made concurrently (thread " << t << ") diverges at value " << got[t].first_difference(reference);
  }
}

inline void out_of_range_action_refused(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject, 2);
  const uint32_t nf = h.spec.num_features();
  const uint32_t na = h.spec.num_actions();
  tx::EnvRef e(h.object);
  uint64_t ep = 0;
  std::vector<double> obs(nf);
  e.reset(tx::derive_seed(21, ep), obs.data());
  drive(e, nf, random_actions(na, 5, 10), 21, ep);
  tx::Object reference = h.object;
  for (uint32_t bad : {na, na + 1, 0xFFFFFFFFu}) {
    expect_refused(
        report, [&] { e.step(bad, obs.data()); }, TX_ERR_INVALID_ARGUMENT, "action",
        "step(" + std::to_string(bad) + ") with " + std::to_string(na) + " actions");
  }
  // A refused step changes nothing.
  const auto rest = random_actions(na, 60, 11);
  uint64_t ep_r = ep;
  const Transcript to = drive(e, nf, rest, 21, ep);
  const Transcript tr = drive(tx::EnvRef(reference), nf, rest, 21, ep_r);
  TEXPLORE_EXPECT(report, to == tr) << "a refused step changed the environment";
}

inline void seed_experiences_well_formed(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject, 2);
  const tx::EnvSpec& s = h.spec;
  tx::EnvRef e(h.object);
  std::vector<double> obs(s.num_features());
  e.reset(1, obs.data());
  const auto seeds = e.seed_experiences(s.num_features());
  for (size_t i = 0; i < seeds.size(); ++i) {
    const tx::Experience& x = seeds[i];
    TEXPLORE_EXPECT_CMP(report, x.action, <, s.num_actions()) << "seed experience " << i;
    TEXPLORE_EXPECT(report, finite_all(x.state.data(), x.state.size())) << "seed experience " << i << ": state";
    TEXPLORE_EXPECT(report, finite_all(x.next_state.data(), x.next_state.size()))
        << "seed experience " << i << ": next state";
    TEXPLORE_EXPECT(report, std::isfinite(x.reward)) << "seed experience " << i << ": reward " << x.reward;
    TEXPLORE_EXPECT(report, !x.terminal || s.episodic) << "seed experience " << i << " of a continuing task is terminal";
  }
  // Asking again gives the same experiences (the array is only valid until the
  // next call, which the SDK's EnvRef already copied out of).
  const auto again = e.seed_experiences(s.num_features());
  TEXPLORE_REQUIRE_CMP(report, again.size(), ==, seeds.size()) << "asked twice, seed_experiences differs";
  for (size_t i = 0; i < seeds.size(); ++i) {
    TEXPLORE_EXPECT(report, again[i].state == seeds[i].state) << "seed experience " << i << " differs when asked again";
    TEXPLORE_EXPECT_CMP(report, again[i].action, ==, seeds[i].action) << "seed experience " << i;
  }
}

// Expects step(0) to be refused with TX_ERR_STATE (abi.h: before the first
// reset and after an episode ended, until the next reset).
inline void expect_step_refused(Report& report, const tx::EnvRef& e, uint32_t nf, const std::string& when) {
  std::vector<double> obs(nf);
  expect_refused(report, [&] { e.step(0, obs.data()); }, TX_ERR_STATE, "", "step " + when);
}

inline void step_before_reset_refused(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject, 5);
  const uint32_t nf = h.spec.num_features();
  expect_step_refused(report, tx::EnvRef(h.object), nf, "before the first reset");
  tx::Object copy = h.object;
  expect_step_refused(report, tx::EnvRef(copy), nf, "on a copy of an env never reset");
  // The refusal changed nothing: after a reset both step alike.
  const auto actions = random_actions(h.spec.num_actions(), 30, 12);
  const Transcript a = run_fresh(tx::EnvRef(h.object), nf, actions, 6);
  const Transcript b = run_fresh(tx::EnvRef(copy), nf, actions, 6);
  TEXPLORE_EXPECT(report, a == b) << "after a refused step and a reset, an env and its copy diverge at value "
                                  << a.first_difference(b);
}

// Episodes that do not end within this many random steps are not waited for.
constexpr uint32_t kEpisodeSearchSteps = 20000;

inline void step_after_episode_end_refused(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject, 7);
  const tx::EnvSpec& s = h.spec;
  const uint32_t nf = s.num_features();
  if (!s.episodic && s.max_steps == 0)
    TEXPLORE_SKIP(report) << "a continuing task without a step cap: no episode ever ends";
  tx::EnvRef e(h.object);
  tx::Rng rng(31, 4);
  std::vector<double> obs(nf);
  e.reset(41, obs.data());
  tx::StepResult r;
  uint32_t t = 0;
  for (; t < kEpisodeSearchSteps && !(r.terminated || r.truncated); ++t) r = e.step(rng.index(s.num_actions()), obs.data());
  if (!(r.terminated || r.truncated))
    TEXPLORE_SKIP(report) << "no episode ended within " << kEpisodeSearchSteps << " random steps";
  const std::string how = r.terminated ? "terminated" : "was truncated";
  const std::string when = "after the episode " + how + " (step " + std::to_string(t) + ")";
  expect_step_refused(report, e, nf, when);
  expect_step_refused(report, e, nf, when + ", asked a second time");
  tx::Object copy = h.object;
  expect_step_refused(report, tx::EnvRef(copy), nf, "on a copy made " + when);
  e.reset(42, obs.data());
  try {
    e.step(0, obs.data());
  } catch (const tx::Error& x) {
    TEXPLORE_FAIL(report) << "step after the reset that followed the episode's end: " << x.what();
  }
}

// TX_ENV_EXT_TRUE_MODEL, when offered: every draw is a distribution over
// observations the spec allows, repeats for the same stream, and leaves the
// env's episode alone.
inline void true_model_well_formed(Report& report, const Subject& subject) {
  EnvHandle h = make(report, subject);
  const tx::EnvSpec& s = h.spec;
  tx::EnvRef e(h.object);
  const tx_env_true_model_ext* ext = e.true_model();
  if (!ext) TEXPLORE_SKIP(report) << "offers no true model (" TX_ENV_EXT_TRUE_MODEL ")";
  const uint32_t nf = s.num_features(), width = nf + 3;
  const uint32_t most = ext->max_outcomes(h.object.c()->instance);
  if (most < 1) TEXPLORE_FAIL(report) << "max_outcomes is 0";
  std::vector<double> obs(nf), before(nf), after(nf), state(nf), again(nf), out, out_again;
  e.reset(5, obs.data());
  e.step(0, before.data());
  tx::Object twin = h.object;  // continues as the env would without the draws
  const double slack = 1e-9 * (1.0 + std::fabs(s.reward_min) + std::fabs(s.reward_max));
  int failures = 0;
  auto valid = [&](const double* x, const char* what, uint32_t draw) {
    for (uint32_t i = 0; i < nf && failures < 10; ++i) {
      const tx::Feature& f = s.features[i];
      const bool ok = std::isfinite(x[i]) && (!f.is_integer || (x[i] == std::floor(x[i]) && x[i] >= f.min && x[i] <= f.max));
      if (!ok) {
        ++failures;
        TEXPLORE_FAIL(report) << "draw " << draw << ": " << what << " feature " << f.name << " = " << x[i]
                              << " is not allowed by the spec";
      }
    }
  };
  const uint32_t draws = subject.workload.count(300, 50);
  for (uint32_t d = 0; d < draws && failures < 10; ++d) {
    const uint32_t a = d % s.num_actions();
    tx::Rng rng(23, d), rng_again(23, d);
    uint32_t count = 0, count_again = 0;
    e.sample_transitions(rng, a, nf, state.data(), out, count);
    e.sample_transitions(rng_again, a, nf, again.data(), out_again, count_again);
    if (count < 1 || count > most) {
      ++failures;
      TEXPLORE_FAIL(report) << "draw " << d << ": " << count << " outcomes, max_outcomes is " << most;
      continue;
    }
    if (count != count_again || state != again || out != out_again) {
      ++failures;
      TEXPLORE_FAIL(report) << "draw " << d << ": the same stream drew another state or distribution";
    }
    valid(state.data(), "state", d);
    double total = 0;
    for (uint32_t k = 0; k < count; ++k) {
      const double* o = &out[static_cast<size_t>(k) * width];
      if (!(o[0] > 0 && o[0] <= 1 + 1e-12)) {
        ++failures;
        TEXPLORE_FAIL(report) << "draw " << d << ": outcome " << k << " has probability " << o[0];
      }
      total += o[0];
      if (!(o[1] >= s.reward_min - slack && o[1] <= s.reward_max + slack)) {
        ++failures;
        TEXPLORE_FAIL(report) << "draw " << d << ": outcome " << k << " has reward " << o[1] << " outside the spec's ["
                              << s.reward_min << ", " << s.reward_max << "]";
      }
      if (o[2] != 0.0 && (o[2] != 1.0 || !s.episodic)) {
        ++failures;
        TEXPLORE_FAIL(report) << "draw " << d << ": outcome " << k << " has terminal " << o[2]
                              << (s.episodic ? " (not 0 or 1)" : " in a continuing task");
      }
      valid(o + 3, "next state", d);
    }
    if (std::fabs(total - 1.0) > 1e-9) {
      ++failures;
      TEXPLORE_FAIL(report) << "draw " << d << ": the probabilities sum to " << total;
    }
  }
  const uint32_t next = s.num_actions() > 1 ? 1 : 0;
  e.step(next, after.data());
  std::vector<double> twin_after(nf);
  tx::EnvRef(twin).step(next, twin_after.data());
  if (after != twin_after) TEXPLORE_FAIL(report) << "drawing from the true model changed the env's episode";
}

}  // namespace env
}  // namespace conformance
}  // namespace texplore
