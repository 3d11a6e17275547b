// The conformance checks themselves: each check of the ABI's demands fails on
// a plugin that breaks its rule (test/fixtures/nonconforming), passes with a
// note on an ABI 1.0 plugin that cannot offer what 1.1 added, and the
// reporting machinery (report.hpp, run.hpp) behaves as documented.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "texplore/conformance/checks.hpp"

namespace tc = texplore::conformance;

namespace {

tc::CheckResult run(tx_kind kind, const std::string& check, const tc::Subject& s) {
  for (const auto& c : tc::suite(kind))
    if (check == c.name) return tc::run_check(c, s);
  ADD_FAILURE() << "the " << texplore::kind_name(kind) << " suite has no check " << check;
  return {};
}

std::string messages(const tc::CheckResult& r) {
  std::string all;
  for (const auto& f : r.failures) all += f.message + "\n";
  return all;
}

bool mentions(const tc::CheckResult& r, const std::string& text) {
  return messages(r).find(text) != std::string::npos;
}

TEST(StateChecks, StepBeforeTheFirstResetMustBeRefused) {
  const auto r = run(TX_KIND_ENV, "StepBeforeResetRefused", tc::env_subject("fixture_unguarded_env", "{}"));
  EXPECT_TRUE(r.failed());
  EXPECT_TRUE(mentions(r, "step before the first reset: was accepted")) << messages(r);
  EXPECT_TRUE(mentions(r, "step on a copy of an env never reset: was accepted")) << messages(r);
}

TEST(StateChecks, StepAfterTheEpisodeEndedMustBeRefused) {
  const auto r = run(TX_KIND_ENV, "StepAfterEpisodeEndRefused", tc::env_subject("fixture_unguarded_env", "{}"));
  EXPECT_TRUE(r.failed());
  EXPECT_TRUE(mentions(r, "step after the episode terminated (step 1): was accepted")) << messages(r);
}

TEST(StateChecks, AnSdkEnvPassesBoth) {
  // The SDK's adapter refuses those steps for every SDK env, even a broken one.
  for (const char* check : {"StepBeforeResetRefused", "StepAfterEpisodeEndRefused"}) {
    const auto r = run(TX_KIND_ENV, check, tc::env_subject("fixture_shared_state_env", "{length: 5}"));
    EXPECT_TRUE(r.passed()) << check << ": " << messages(r);
  }
}

TEST(CopyChecks, SharedStateFailsCopyIsIndependent) {
  const auto r = run(TX_KIND_ENV, "CopyIsIndependent", tc::env_subject("fixture_shared_state_env", "{}"));
  EXPECT_TRUE(r.failed());
  EXPECT_TRUE(mentions(r, "stepping and destroying a copy changed its original")) << messages(r);
}

TEST(AbiChecks, AnUnknownExtensionMustBeNull) {
  const auto r = run(TX_KIND_ENV, "UnknownExtensionIsNull", tc::env_subject("fixture_unguarded_env", "{}"));
  EXPECT_TRUE(r.failed());
  EXPECT_TRUE(mentions(r, "an unknown id must give NULL")) << messages(r);
  EXPECT_TRUE(mentions(r, "get_extension(NULL) is not NULL")) << messages(r);
}

TEST(AbiChecks, AnIdMustBeReverseDns) {
  const auto r = run(TX_KIND_ENV, "HasStableId", tc::env_subject("fixture_unguarded_env", "{}"));
  EXPECT_TRUE(r.failed());
  EXPECT_TRUE(mentions(r, "id 'Unguarded Env' is not reverse-DNS-like")) << messages(r);
}

TEST(AbiChecks, ReverseDnsProblems) {
  for (const char* good : {"org.texplore.env.two_rooms", "com.example.fixture.counting_env", "io.x-y.Z9"})
    EXPECT_EQ(tc::reverse_dns_problem(good), "") << good;
  EXPECT_NE(tc::reverse_dns_problem("com.example").find("at least three"), std::string::npos);
  EXPECT_NE(tc::reverse_dns_problem("com..example.x").find("empty label"), std::string::npos);
  EXPECT_NE(tc::reverse_dns_problem("com.example.").find("empty label"), std::string::npos);
  EXPECT_NE(tc::reverse_dns_problem("9com.example.x").find("no top-level domain"), std::string::npos);
  EXPECT_NE(tc::reverse_dns_problem("com.my plugin.x").find("contains ' '"), std::string::npos);
}

TEST(AbiChecks, DeclaredFeaturesMustMatchTheExplorersFunctions) {
  const auto r = run(TX_KIND_EXPLORER, "FeaturesMatchFunctions",
                     tc::explorer_subject("fixture_feature_explorer", "{}", "two_rooms", "{}"));
  EXPECT_TRUE(r.failed());
  EXPECT_TRUE(mentions(r, "declares org.texplore.explorer.planning_bonus but its vtable lacks planning_bonus"))
      << messages(r);
  EXPECT_TRUE(mentions(r, "offers episode_end but does not declare org.texplore.explorer.episode_end")) << messages(r);
}

TEST(AbiChecks, FeatureDropNeedsItsParameter) {
  const auto r = run(TX_KIND_LEARNER, "FeaturesMatchFunctions", tc::learner_subject("fixture_feature_learner", "{}", 3));
  EXPECT_TRUE(r.failed());
  EXPECT_TRUE(mentions(r, "declares org.texplore.learner.feature_drop but has no real parameter 'feature_drop'"))
      << messages(r);
}

TEST(AbiChecks, SdkPluginsDeclareWhatTheyOffer) {
  // c45_tree has feature_drop, random_forest is an ensemble, tabular_model
  // offers a distribution, vehicle_velocity runs in real time.
  const std::vector<std::pair<tx_kind, tc::Subject>> subjects{
      {TX_KIND_LEARNER, tc::learner_subject("c45_tree", "{}", 3)},
      {TX_KIND_LEARNER, tc::learner_subject("random_forest", "{}", 3)},
      {TX_KIND_MODEL, tc::model_subject("tabular_model", "{}", "two_rooms", "{}", 0)},
      {TX_KIND_ENV, tc::env_subject("vehicle_velocity", "{}")},
      {TX_KIND_EXPLORER, tc::explorer_subject("greedy", "{}", "two_rooms", "{}")}};
  for (const auto& [kind, s] : subjects) {
    const auto r = run(kind, "FeaturesMatchFunctions", s);
    EXPECT_TRUE(r.passed()) << s.name << ": " << messages(r);
    EXPECT_TRUE(r.notes.empty()) << s.name << ": " << r.notes.front();
  }
}

// An ABI 1.0 plugin has no extensions, features or id: notes, not failures.
TEST(AbiChecks, AnAbi10PluginGetsNotes) {
  const tc::Subject s = tc::env_subject("legacy_chain", "{}");
  for (const char* check : {"UnknownExtensionIsNull", "FeaturesMatchFunctions", "HasStableId", "VtableWellFormed"}) {
    const auto r = run(TX_KIND_ENV, check, s);
    EXPECT_TRUE(r.passed()) << check << ": " << messages(r);
  }
  EXPECT_EQ(run(TX_KIND_ENV, "UnknownExtensionIsNull", s).notes.at(0), "an ABI 1.0 vtable (88 bytes): no extensions");
  EXPECT_EQ(run(TX_KIND_ENV, "FeaturesMatchFunctions", s).notes.at(0), "an ABI 1.0 factory: declares no features");
  EXPECT_NE(run(TX_KIND_ENV, "HasStableId", s).notes.at(0).find("no stable id"), std::string::npos);
}

// The host refuses these vtables at load, so the check is tried on vtables
// made here.
TEST(AbiChecks, ShortVtablesAndNullRequiredFunctionsAreReported) {
  tx_env_vtable v{};
  v.struct_size = static_cast<uint32_t>(offsetof(tx_env_vtable, step));
  tc::CheckResult r;
  tc::RecordingReport report(r);
  EXPECT_THROW(tc::check_vtable(report, TX_KIND_ENV, &v, "the vtable"), tc::CheckStopped);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures[0].message.find("the vtable is 40 bytes (struct_size), ABI 1.0 needs at least 88 for a env"),
            std::string::npos)
      << r.failures[0].message;

  tc::CheckResult r2;
  tc::RecordingReport report2(r2);
  v.struct_size = sizeof(v);
  tc::check_vtable(report2, TX_KIND_ENV, &v, "the vtable");
  EXPECT_EQ(r2.failure_count, 6u) << "every required function is NULL";
  EXPECT_EQ(r2.failures.at(4).message, "the vtable lacks the required function 'step' (NULL)");
}

TEST(Report, ExpectGoesOnRequireStopsAndMessagesShowBothValues) {
  const tc::Check check{"Example", [](tc::Report& report, const tc::Subject&) {
                          TEXPLORE_EXPECT(report, 1 == 2) << "first";
                          TEXPLORE_EXPECT_CMP(report, 1 + 1, ==, 3) << "second";
                          TEXPLORE_EXPECT(report, true) << "never";
                          TEXPLORE_NOTE(report) << "a remark";
                          TEXPLORE_REQUIRE(report, false) << "third";
                          TEXPLORE_FAIL(report) << "unreachable";
                        }};
  const tc::CheckResult r = tc::run_check(check, tc::Subject{});
  EXPECT_TRUE(r.failed());
  ASSERT_EQ(r.failure_count, 3u) << messages(r);
  EXPECT_EQ(r.failures[0].message, "first");
  EXPECT_EQ(r.failures[1].message, "expected 1 + 1 == 3, got 2 vs 3: second");
  EXPECT_EQ(r.failures[2].message, "third");
  EXPECT_NE(r.failures[0].file.find("test_checks.cpp"), std::string::npos);
  EXPECT_GT(r.failures[0].line, 0);
  EXPECT_EQ(r.notes, std::vector<std::string>{"a remark"});
}

TEST(Report, SkipEndsTheCheckAndAFailureBeforeItWins) {
  const tc::Check skipping{"Skipping", [](tc::Report& report, const tc::Subject&) {
                             TEXPLORE_SKIP(report) << "not offered";
                             TEXPLORE_FAIL(report) << "unreachable";
                           }};
  const tc::CheckResult skipped = tc::run_check(skipping, tc::Subject{});
  EXPECT_TRUE(skipped.skipped());
  EXPECT_EQ(skipped.skip_reason, "not offered");
  EXPECT_EQ(skipped.failure_count, 0u);

  const tc::Check failing_then_skipping{"FailingThenSkipping", [](tc::Report& report, const tc::Subject&) {
                                          TEXPLORE_FAIL(report) << "broken";
                                          TEXPLORE_SKIP(report) << "not offered";
                                        }};
  EXPECT_TRUE(tc::run_check(failing_then_skipping, tc::Subject{}).failed());
}

TEST(Report, AnUnexpectedErrorEndsTheCheckAsAFailure) {
  const tc::Check throwing{"Throwing", [](tc::Report&, const tc::Subject&) {
                             throw tx::Error(TX_ERR_INTERNAL, "boom");
                           }};
  const tc::CheckResult r = tc::run_check(throwing, tc::Subject{});
  EXPECT_TRUE(r.failed());
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].message, "stopped by an unexpected error: boom");
  EXPECT_EQ(r.failures[0].file, "");
}

TEST(Report, AMissingPluginStopsTheCheckNamingTheSearchPath) {
  const auto r = run(TX_KIND_ENV, "SpecSanity", tc::env_subject("definitely_not_a_plugin", "{}"));
  EXPECT_TRUE(r.failed());
  ASSERT_EQ(r.failure_count, 1u);
  EXPECT_NE(r.failures[0].message.find("plugin 'definitely_not_a_plugin' was not found"), std::string::npos);
  EXPECT_NE(r.failures[0].message.find("Search path:"), std::string::npos);
}

TEST(Suites, EveryKindHasTheChecksOfAllKinds) {
  for (tx_kind kind : {TX_KIND_ENV, TX_KIND_LEARNER, TX_KIND_MODEL, TX_KIND_PLANNER, TX_KIND_EXPLORER}) {
    std::vector<std::string> names;
    for (const auto& c : tc::suite(kind)) names.push_back(c.name);
    for (const char* common : {"VtableWellFormed", "UnknownExtensionIsNull", "FeaturesMatchFunctions", "HasStableId",
                               "UnknownParameterRefused", "BadParameterValuesRefused", "Documented"})
      EXPECT_NE(std::find(names.begin(), names.end(), common), names.end()) << texplore::kind_name(kind) << ": " << common;
  }
}

}  // namespace
