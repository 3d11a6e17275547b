// The texplore executable: each bad input gives a one-line error naming the
// file, the place and the cause, a non-zero exit, and writes no results.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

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

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("texplore_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string experiment(const std::string& env_params, const std::string& extra = "") {
    return "env: {name: two_rooms, params: " + env_params + "}\n"
           "agent: {model: {name: tabular_model, params: {known_count: 2}}, planner: value_iteration}\n"
           "experiment: {trials: 2, episodes: 3, output: " + (dir_ / "out").string() + "}\n" + extra;
  }
  fs::path dir_;
};

bool one_line(const std::string& s) {
  return !s.empty() && s.find('\n') == s.size() - 1;
}

TEST_F(Cli, HelpForEveryCommand) {
  for (const char* c : {"--help", "run --help", "check --help", "plugins --help", "describe --help"}) {
    const CliRun r = texplore(c);
    EXPECT_EQ(r.status, 0) << c;
    EXPECT_NE(r.output.find("usage: texplore"), std::string::npos) << c;
  }
}

TEST_F(Cli, PluginsListsKindNameVersionFile) {
  const CliRun r = texplore("plugins");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("explorer greedy"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tx_tabular_model.so"), std::string::npos) << r.output;
}

TEST_F(Cli, DescribeShowsParametersWithDefaults) {
  const CliRun r = texplore("describe epsilon_greedy");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("epsilon (real, default 0.1, range [0, 1])"), std::string::npos) << r.output;
  const CliRun bad = texplore("describe nope");
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(one_line(bad.output)) << bad.output;
}

TEST_F(Cli, CheckAcceptsAValidFile) {
  const CliRun r = texplore("check " + write("ok.yaml", experiment("{stochastic: true}")));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(": ok:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "check runs nothing";
}

// An explorer the composed agent cannot serve is bad input for `check`, and
// so are the explorers' own semantic refusals: one line naming the file and
// the place, exit 1.
TEST_F(Cli, CheckRefusesExplorersTheAgentCannotServe) {
  const std::string agent = "agent:\n  model: tabular_model\n  planner: uct_planner\n  explorer: ";
  const std::pair<std::string, std::string> cases[] = {
      {"{name: variance_bonus, params: {v: 10}}", "agent.explorer: explorer 'variance_bonus' plans with the model's"},
      {"boss_like", "agent.explorer: explorer 'boss_like' plans on every member"},
      {"{name: vanir, params: {v: 0, n: 0, task_reward: replace}}", "agent.explorer.params.task_reward"},
      {"{name: texplore_ee, params: {}}", "v_min"},
      {"{name: leo, params: {strategies: [greedy, vanir_medium_vn], feature_strategies: false}}",
       "agent.explorer.params.strategies[1]: unknown strategy"},
  };
  for (const auto& [explorer, expected] : cases) {
    const std::string file = write("exp.yaml", "env: two_rooms\n" + agent + explorer + "\n");
    const CliRun r = texplore("check " + file);
    EXPECT_EQ(r.status, 1) << explorer << ": " << r.output;
    EXPECT_TRUE(one_line(r.output)) << explorer << ": " << r.output;
    EXPECT_NE(r.output.find(file + ":"), std::string::npos) << explorer << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << explorer << ": " << r.output;
  }
}

TEST_F(Cli, RunWritesCsvSummaryAndResolvedConfig) {
  const CliRun r = texplore("run --quiet " + write("ok.yaml", experiment("{}")));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "episodes.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
  std::ifstream resolved(dir_ / "out" / "config.resolved.yaml");
  std::string text((std::istreambuf_iterator<char>(resolved)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("stochastic: true"), std::string::npos) << "defaults filled in: " << text;
  std::ifstream csv(dir_ / "out" / "episodes.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 1 + 2 * 3);
}

struct BadCase {
  const char* name;
  const char* file_text;  // %OUT% is replaced by the output folder
  const char* expect;     // substring of the one-line error
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class CliBadInput : public Cli, public ::testing::WithParamInterface<BadCase> {};

TEST_P(CliBadInput, OneLineErrorNonZeroExitNoResults) {
  std::string text = GetParam().file_text;
  const std::string out = (dir_ / "out").string();
  for (size_t p; (p = text.find("%OUT%")) != std::string::npos;) text.replace(p, 5, out);
  const std::string file = write("bad.yaml", text);
  for (const char* cmd : {"check ", "run "}) {
    const CliRun r = texplore(cmd + file);
    EXPECT_EQ(r.status, 1) << cmd << r.output;
    EXPECT_TRUE(one_line(r.output)) << cmd << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << "names the file: " << r.output;
    EXPECT_NE(r.output.find(GetParam().expect), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "no results for a bad file";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadCase{"malformed", "env: [two_rooms\nagent: {}\n", "malformed YAML"},
        BadCase{"unknown_key", "env: two_rooms\nagnet: {}\n", ":2:1: agnet: unknown key 'agnet'"},
        BadCase{"wrong_type",
                "env: two_rooms\nagent: {model: tabular_model, planner: value_iteration}\n"
                "experiment: {episodes: ten, output: %OUT%}\n",
                ":3:24: experiment.episodes: expected an integer, got 'ten'"},
        BadCase{"missing_key", "env: two_rooms\nagent: {model: tabular_model}\n",
                "agent.planner: missing required key 'planner'"},
        BadCase{"unknown_plugin",
                "env: two_romos\nagent: {model: tabular_model, planner: value_iteration}\n"
                "experiment: {output: %OUT%}\n",
                ":1:6: env: unknown env plugin 'two_romos'"},
        BadCase{"schema_refuses",
                "env: two_rooms\nagent: {model: {name: tabular_model, params: {known_count: 0}}, "
                "planner: value_iteration}\nexperiment: {output: %OUT%}\n",
                "agent.model.params.known_count: value 0 is below the minimum 1"},
        BadCase{"unknown_param",
                "env: {name: two_rooms, params: {stochastik: true}}\n"
                "agent: {model: tabular_model, planner: value_iteration}\nexperiment: {output: %OUT%}\n",
                ":1:33: env.params.stochastik: unknown parameter of 'two_rooms'"},
        BadCase{"plugin_file_missing",
                "plugins: {files: [nothere.so]}\nenv: two_rooms\n"
                "agent: {model: tabular_model, planner: value_iteration}\nexperiment: {output: %OUT%}\n",
                "nothere.so: no such plugin file"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST_F(Cli, HelpCommandShowsACommandsHelp) {
  const CliRun r = texplore("help check");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output.rfind("usage: texplore check FILE.yaml", 0), 0u) << r.output;
  EXPECT_EQ(texplore("help frobnicate").status, 2);
}

// Errors the command-line parser finds keep the one-line style of ours.
TEST_F(Cli, ParserErrorsAreOneLineNamingTheCommand) {
  for (const char* args : {"run x.yaml --trials", "run x.yaml --bogus 1", "check x.yaml --quiet",
                           "describe --plugin-path"}) {
    const CliRun r = texplore(args);
    const std::string cmd = std::string(args).substr(0, std::string(args).find(' '));
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_TRUE(one_line(r.output)) << args << ": " << r.output;
    EXPECT_EQ(r.output.rfind("texplore " + cmd + ": ", 0), 0u) << r.output;
    EXPECT_NE(r.output.find("(see 'texplore " + cmd + " --help')"), std::string::npos) << r.output;
  }
}

// Overrides keep the ranges of the keys they override: a value is never
// narrowed (4294967297 trials used to run 1), and the message names the
// option, not a file the run would have written.
TEST_F(Cli, OverridesOutOfRangeAreRefusedNamingTheOption) {
  const std::string file = write("ok.yaml", experiment("{}"));
  struct Case {
    const char* args;
    const char* expect;
  };
  for (const Case& c : {Case{"--trials 4294967297", "--trials must be between 1 and 100000, got 4294967297"},
                        Case{"--trials 0", "--trials must be between 1 and 100000, got 0"},
                        Case{"--episodes 100000001", "--episodes must be between 1 and 100000000, got 100000001"},
                        Case{"--seed 4611686018427387905",
                             "--seed must be between 0 and 4611686018427387904, got 4611686018427387905"},
                        Case{"--trials 99999999999999999999999", "--trials is too large: '99999999999999999999999'"},
                        Case{"--trials +3", "--trials expects a non-negative integer, got '+3'"}}) {
    for (const char* cmd : {"run ", "sweep "}) {
      const CliRun r = texplore(cmd + file + " " + c.args);
      EXPECT_EQ(r.status, 2) << cmd << c.args << ": " << r.output;
      EXPECT_TRUE(one_line(r.output)) << r.output;
      EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
      EXPECT_EQ(r.output.find("config.resolved.yaml"), std::string::npos) << r.output;
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  const CliRun top = texplore("run --quiet " + file + " --trials 1 --seed 4611686018427387904");
  EXPECT_EQ(top.status, 0) << "the limits themselves are accepted: " << top.output;
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(texplore("").status, 2);
  EXPECT_EQ(texplore("frobnicate").status, 2);
  EXPECT_EQ(texplore("run").status, 2);
  EXPECT_EQ(texplore("run x.yaml --trials -1").status, 2);
  EXPECT_EQ(texplore("run x.yaml --bogus 1").status, 2);
}

}  // namespace
