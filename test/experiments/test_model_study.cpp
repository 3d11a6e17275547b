// texplore model-study: the model comparison of the book's Section 5.2.1 on
// real plugins (a table and a C4.5 tree learning the deterministic Two
// Room), its output files and determinism, and its errors.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "helpers.hpp"

namespace {

using namespace txtest;
using ModelStudy = TempDir;

std::string study_file(const fs::path& out, const std::string& block) {
  return "name: small_study\n"
         "env: {name: two_rooms, params: {stochastic: false}}\n"
         "agent:\n"
         "  model: {name: texplore_model, params: {learner: {name: tabular, params: {nbins: [0]}}}}\n" +
         // A study plans nothing: its planner may be left out (and is, but for
         // the file without a study).
         std::string(block.empty() ? "  planner: uct_planner\n" : "") +
         "experiment: {output: " + out.string() + "}\n" + block +
         "sweep:\n"
         "  variants:\n"
         "    - name: tabular\n"
         "    - name: c45\n"
         "      set: {agent.model.params.learner: c45_tree}\n";
}

const char* kBlock =
    "model_study: {data_sets: 3, train_sizes: [10, 50, 400], test_size: 200, episode_steps: 100, seed: 5}\n";

// run -> size -> {state error, unknown share}, averaged over the data sets.
std::map<std::string, std::map<int, std::pair<double, double>>> read_scores(const fs::path& csv) {
  std::map<std::string, std::map<int, std::pair<double, double>>> m;
  std::istringstream in(read(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "run,data_set,train_size,state_error,reward_error,unknown_share");
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string run, set, size, state, reward, unknown;
    std::getline(ss, run, ',');
    std::getline(ss, set, ',');
    std::getline(ss, size, ',');
    std::getline(ss, state, ',');
    std::getline(ss, reward, ',');
    std::getline(ss, unknown, ',');
    auto& e = m[run][std::stoi(size)];
    e.first += std::stod(state) / 3;
    e.second += std::stod(unknown) / 3;
  }
  return m;
}

TEST_F(ModelStudy, ScoresEveryModelOnEveryPrefixAndRepeatsExactly) {
  const fs::path file = dir_ / "study.yaml";
  write(file, study_file(dir_ / "out", kBlock));
  CliRun r = cli("model-study " + file.string() + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 models x 3 data sets (400 training, 200 test experiences each)"), std::string::npos)
      << r.output;
  const std::string first = read(dir_ / "out" / "model_study.csv");
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 1 + 2 * 3 * 3);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.csv"));
  const auto s = read_scores(dir_ / "out" / "model_study.csv");
  // A table of the deterministic Two Room is exact where it knows, and knows
  // more with more data; a tree generalises, so it knows everything at once.
  EXPECT_LT(s.at("tabular").at(400).second, s.at("tabular").at(10).second);
  EXPECT_GT(s.at("tabular").at(10).second, 0.3);
  EXPECT_LT(s.at("tabular").at(400).first, s.at("tabular").at(10).first);
  EXPECT_EQ(s.at("c45").at(10).second, 0.0);
  EXPECT_LT(s.at("c45").at(400).first, 0.05);
  // Every model saw the same data: a rerun gives the same file, with --jobs 1 too.
  r = cli("model-study " + file.string() + " --jobs 1 --output " + (dir_ / "again").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(read(dir_ / "again" / "model_study.csv"), first);
}

TEST_F(ModelStudy, BadFilesAreRefusedInOneLineNamingThePlace) {
  const fs::path file = dir_ / "study.yaml";
  auto refusal = [&](const std::string& block) {
    write(file, study_file(dir_ / "out", block));
    const CliRun r = cli("model-study " + file.string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(one_line(r.output)) << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
    return r.output;
  };
  EXPECT_NE(refusal("").find("no model_study block"), std::string::npos);
  EXPECT_NE(refusal("model_study: {train_sizes: [100, 50]}\n").find("training sizes must ascend"),
            std::string::npos);
  EXPECT_NE(refusal("model_study: {train_sizes: []}\n").find("non-empty list"), std::string::npos);
  EXPECT_NE(refusal("model_study: {sizes: [10]}\n").find("unknown key 'sizes'"), std::string::npos);
  EXPECT_NE(refusal("model_study: {train_sizes: [10], data_sets: 1}\n").find("outside [2, 10000]"),
            std::string::npos);
  EXPECT_EQ(cli("model-study").status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
