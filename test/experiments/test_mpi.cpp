// texplore sweep under mpirun -np 2 on this machine: rank 0 gathers every
// trial into the same layout, with results equal to one process's.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "texplore/core/results.hpp"

namespace {

using namespace txtest;

// Root may run mpirun only when told so; shared memory only, no network.
const std::string kMpiEnv =
    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader "
    "OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1 "
    "OMPI_MCA_plm_rsh_agent=false ";

void skip_without_mpi() {
  if (!TEXPLORE_TEST_WITH_MPI) GTEST_SKIP() << "texplore was built without MPI (apt-get install libopenmpi-dev)";
  if (std::string(TEXPLORE_MPIRUN).empty() || !fs::exists(TEXPLORE_MPIRUN))
    GTEST_SKIP() << "mpirun is not installed (apt-get install openmpi-bin)";
}

std::string mpirun(int ranks, const std::string& args) {
  return kMpiEnv + "'" + std::string(TEXPLORE_MPIRUN) + "' --oversubscribe -np " + std::to_string(ranks) +
         " \"$T\" " + args;
}

std::string sweep(const fs::path& out) {
  return "name: mpi\n"
         "env: two_rooms\n"
         "agent:\n"
         "  model: {name: tabular_model, params: {known_count: 2}}\n"
         "  planner: value_iteration\n"
         "experiment: {trials: 5, episodes: 10, seed: 3, output: " + out.string() + "}\n"
         "sweep: {env.params.stochastic: [true, false]}\n";
}

using Mpi = TempDir;

TEST_F(Mpi, TwoRanksGiveTheSameResultsAsOneProcess) {
  skip_without_mpi();
  const std::string f = file("s.yaml", sweep(dir_ / "unused"));
  const CliRun two = shell(mpirun(2, "sweep " + f + " --quiet --jobs 1 --output " + (dir_ / "mpi").string()));
  ASSERT_EQ(two.status, 0) << two.output;
  EXPECT_NE(two.output.find("on 1 thread x 2 MPI ranks"), std::string::npos) << two.output;
  const CliRun one = cli("sweep " + f + " --quiet --jobs 1 --output " + (dir_ / "one").string());
  ASSERT_EQ(one.status, 0) << one.output;

  const std::string a = experiment_fingerprint(dir_ / "mpi"), b = experiment_fingerprint(dir_ / "one");
  EXPECT_GT(a.size(), 300u);
  EXPECT_EQ(a, b);
  // Both ranks computed trials; rank 0 wrote them all.
  size_t by_rank1 = 0, total = 0;
  for (const char* run : {"stochastic=true", "stochastic=false"})
    for (int t = 0; t < 5; ++t) {
      const auto rec = texplore::parse_trial_file(
          read(dir_ / "mpi" / run / "trials" / texplore::trial_file_name(t)), "t");
      ++total;
      by_rank1 += rec.worker.rfind("rank 1 of 2", 0) == 0 ? 1 : 0;
    }
  EXPECT_EQ(total, 10u);
  EXPECT_GE(by_rank1, 1u) << "rank 1 ran trials";
  EXPECT_LT(by_rank1, 10u) << "rank 0 ran trials";
}

TEST_F(Mpi, ResumeUnderMpiCompletesTheExperiment) {
  skip_without_mpi();
  const std::string f = file("s.yaml", sweep(dir_ / "out"));
  ASSERT_EQ(cli("sweep " + f + " --quiet").status, 0);
  const std::string full = experiment_fingerprint(dir_ / "out");
  fs::remove(dir_ / "out" / "stochastic=true" / "trials" / texplore::trial_file_name(0));
  fs::remove(dir_ / "out" / "stochastic=false" / "trials" / texplore::trial_file_name(4));
  const CliRun r = shell(mpirun(2, "run --resume " + (dir_ / "out").string() + " --quiet"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 trials of 2 runs (8 already saved)"), std::string::npos) << r.output;
  EXPECT_EQ(experiment_fingerprint(dir_ / "out"), full);
}

TEST_F(Mpi, ABadFileIsReportedOnceAndEveryRankExits) {
  skip_without_mpi();
  const std::string f = file("bad.yaml", "env: two_rooms\nagnet: {}\n");
  const CliRun r = shell(mpirun(2, "sweep " + f));
  EXPECT_NE(r.status, 0);
  const std::string needle = "unknown key 'agnet'";
  const size_t first = r.output.find(needle);
  EXPECT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(needle, first + 1), std::string::npos) << "reported by rank 0 only:\n" << r.output;
}

}  // namespace
