// `texplore conform`: runs a plugin's conformance suite from the command line
// (the built binary, as a third party runs it): one PASS/SKIP/FAIL line per
// check and a summary; exit 0 when nothing failed, 1 for a failed check or
// bad input (a one-line error), 2 for a usage error.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct CliRun {
  int status = -1;
  std::string output;
};

CliRun texplore(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string("TEXPLORE_PLUGIN_PATH= ") + TEXPLORE_EXE + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

bool has_line_starting(const std::string& output, const std::string& start) {
  return output.rfind(start, 0) == 0 || output.find("\n" + start) != std::string::npos;
}

class Conform : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("texplore_conform_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(Conform, HelpDocumentsTheCommand) {
  const CliRun r = texplore("conform --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output.rfind("usage: texplore conform PLUGIN", 0), 0u) << r.output;
  for (const char* word : {"--params FILE", "--env NAME", "--env-params FILE", "--model NAME", "exit status"})
    EXPECT_NE(r.output.find(word), std::string::npos) << word;
  EXPECT_NE(texplore("--help").output.find("conform PLUGIN"), std::string::npos) << "listed in the main help";
}

TEST_F(Conform, PassesABuiltInPluginByName) {
  const CliRun r = texplore("conform two_rooms");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "conform two_rooms (env ")) << r.output;
  for (const char* check : {"SpecSanity", "CopyIsIndependent", "StepBeforeResetRefused", "StepAfterEpisodeEndRefused",
                            "VtableWellFormed", "UnknownExtensionIsNull", "FeaturesMatchFunctions", "HasStableId",
                            "Documented"})
    EXPECT_TRUE(has_line_starting(r.output, std::string("PASS ") + check)) << check << "\n" << r.output;
  EXPECT_EQ(r.output.find("FAIL"), std::string::npos) << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "two_rooms: 18 checks: 17 passed, 0 failed, 1 skipped")) << r.output;
}

TEST_F(Conform, ChecksAnExplorerInTheEnvironmentGiven) {
  const std::string params = write("taxi.yaml", "stochastic: true\n");
  const CliRun r = texplore("conform epsilon_greedy --env taxi --env-params " + params);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "  in env taxi")) << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "PASS ChoosesValidActions")) << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "SKIP PlanningBonusWellFormed: epsilon_greedy adds no planning bonus"))
      << r.output;
}

// A fixture library (no stable id: a note, not a failure) with a plugin of
// each of four kinds, given by path: every plugin in it is checked.
TEST_F(Conform, PassesAFixtureLibraryByPath) {
  const std::string so = std::string(TEXPLORE_FIXTURE_REFERENCE_DIR) + "/tx_fixture_reference.so";
  const CliRun r = texplore("conform " + so);
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* header : {"conform fixture_table_learner (learner", "conform fixture_factored_model (model",
                             "conform fixture_rollout_planner (planner", "conform fixture_epsilon_greedy (explorer"})
    EXPECT_TRUE(has_line_starting(r.output, header)) << header << "\n" << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "PASS HasStableId (note: no stable id")) << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "4 plugins, ")) << r.output;
  EXPECT_EQ(r.output.find("FAIL"), std::string::npos) << r.output;
}

TEST_F(Conform, FailsANonConformingPlugin) {
  const std::string so = std::string(TEXPLORE_FIXTURE_NONCONFORMING_DIR) + "/tx_fixture_shared_state_env.so";
  const CliRun r = texplore("conform " + so);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "FAIL CopyIsIndependent: stepping and destroying a copy changed its original"))
      << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "PASS SpecSanity")) << "the other checks still run\n" << r.output;
  EXPECT_NE(r.output.find(" failed, "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("failed, 0 failed"), std::string::npos) << r.output;
}

TEST_F(Conform, VerboseListsEveryFailureWithItsPlace) {
  const std::string so = std::string(TEXPLORE_FIXTURE_NONCONFORMING_DIR) + "/tx_fixture_shared_state_env.so";
  const CliRun r = texplore("conform --verbose " + so);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("(env.hpp:"), std::string::npos) << r.output;
}

// The host refuses a library whose vtable is shorter than ABI 1.0's: that is
// the plugin failing, reported as a check.
TEST_F(Conform, ReportsALibraryTheHostRefuses) {
  const std::string so = std::string(TEXPLORE_FIXTURE_BROKEN_DIR) + "/tx_fixture_short.so";
  const CliRun r = texplore("conform " + so);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has_line_starting(r.output, "FAIL Loads: " + so)) << r.output;
  EXPECT_NE(r.output.find("ABI 1.0 needs at least"), std::string::npos) << r.output;
}

struct BadInput {
  const char* name;
  const char* args;         // %DIR% is the test's folder
  const char* params_text;  // written to %DIR%/params.yaml when not null
  const char* expect;       // substring of the one-line error
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class ConformBadInput : public Conform, public ::testing::WithParamInterface<BadInput> {};

TEST_P(ConformBadInput, OneLineErrorExitOne) {
  std::string args = GetParam().args;
  for (size_t p; (p = args.find("%DIR%")) != std::string::npos;) args.replace(p, 5, dir_.string());
  if (GetParam().params_text) write("params.yaml", GetParam().params_text);
  const CliRun r = texplore("conform " + args);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(one_line(r.output)) << r.output;
  EXPECT_NE(r.output.find(GetParam().expect), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ConformBadInput,
    ::testing::Values(
        BadInput{"missing_file", "%DIR%/nothere.so", nullptr, "nothere.so: no such plugin file"},
        BadInput{"unknown_name", "two_romos", nullptr, "unknown plugin 'two_romos'"},
        BadInput{"malformed_params", "two_rooms --params %DIR%/params.yaml", "{stochastic: [true\n",
                 "params.yaml:"},
        BadInput{"params_not_a_map", "two_rooms --params %DIR%/params.yaml", "- 1\n- 2\n",
                 "params.yaml:1:1: the parameters must be a YAML map"},
        BadInput{"unknown_param", "two_rooms --params %DIR%/params.yaml", "stochastik: true\n",
                 "params.yaml:1:1: stochastik: unknown parameter of 'two_rooms'"},
        BadInput{"params_file_missing", "two_rooms --params %DIR%/none.yaml", nullptr,
                 "none.yaml: cannot read the parameters given with --params"},
        BadInput{"unknown_env", "greedy --env two_romos", nullptr, "plugin 'two_romos' was not found"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST_F(Conform, UsageErrorsExitTwo) {
  for (const char* args : {"conform", "conform two_rooms taxi", "conform two_rooms --history x",
                           "conform two_rooms --inputs 0", "conform two_rooms --bogus"}) {
    const CliRun r = texplore(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_TRUE(one_line(r.output)) << args << ": " << r.output;
    EXPECT_EQ(r.output.rfind("texplore conform: ", 0), 0u) << r.output;
  }
}

}  // namespace
