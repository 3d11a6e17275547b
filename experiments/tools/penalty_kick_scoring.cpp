// Book Fig. 6.5 from a Penalty Kick run's trial files: the share of kicks
// that scored at each ball position over the final episodes of every trial.
// An episode's ball position is its X (the ball's image column, in 2-pixel
// bins), which never changes within an episode, so it is read from the
// episode's recorded visits (experiment.record_visits: true); the episode
// scored when its return is positive (+20 less the leg moves; a miss is -2
// and a fall -20, less the moves).
//
//   build/bin/penalty_kick_scoring RUN_DIR [final_episodes=200]
//
// RUN_DIR is one run's folder (with trials/); for a sweep, one subfolder.
// Prints one line per X seen: the ball offsets (mm) that map to it, the
// tries, the kicks that scored and their share.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Tally {
  uint64_t tries = 0, scored = 0;
};

// The surrogate's X = floor(round(20 + 0.9 b) / 2): the offsets b giving X.
void offsets_of(int x, double& lo, double& hi) {
  lo = std::max(0.0, (2.0 * x - 0.5 - 20) / 0.9);
  hi = std::min(130.0, (2.0 * x + 1.5 - 20) / 0.9);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: penalty_kick_scoring RUN_DIR [final_episodes=200]\n");
    return 2;
  }
  const fs::path dir = fs::path(argv[1]) / "trials";
  const long final_episodes = argc == 3 ? std::strtol(argv[2], nullptr, 10) : 200;
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || final_episodes <= 0) {
    std::fprintf(stderr, "penalty_kick_scoring: %s: %s\n", dir.c_str(),
                 final_episodes <= 0 ? "final_episodes must be positive" : "no trials folder");
    return 2;
  }
  std::map<int, Tally> by_x;
  uint64_t trials = 0, without_visits = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".csv") continue;
    std::ifstream in(entry.path());
    std::map<long, double> returns;  // episode -> return
    std::map<long, int> x_of;        // episode -> X
    long episodes = 0;
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("e ", 0) == 0) {  // e trial,episode,return,...
        std::stringstream ss(line.substr(2));
        std::string trial, episode, ret;
        std::getline(ss, trial, ',');
        std::getline(ss, episode, ',');
        std::getline(ss, ret, ',');
        returns[std::stol(episode)] = std::stod(ret);
        episodes = std::max(episodes, std::stol(episode) + 1);
      } else if (line.rfind("v ", 0) == 0) {  // v episode count X FOOT-SHIFT
        std::stringstream ss(line.substr(2));
        long episode = 0, count = 0;
        double x = 0;
        ss >> episode >> count >> x;
        x_of[episode] = static_cast<int>(std::lround(x));
      }
    }
    ++trials;
    for (const auto& [episode, ret] : returns) {
      if (episode < episodes - final_episodes) continue;
      const auto it = x_of.find(episode);
      if (it == x_of.end()) {
        ++without_visits;
        continue;
      }
      Tally& t = by_x[it->second];
      ++t.tries;
      if (ret > 0) ++t.scored;
    }
  }
  if (trials == 0) {
    std::fprintf(stderr, "penalty_kick_scoring: %s: no trial files\n", dir.c_str());
    return 2;
  }
  if (without_visits > 0)
    std::fprintf(stderr, "penalty_kick_scoring: %llu episodes have no recorded visits (run with record_visits: true)\n",
                 static_cast<unsigned long long>(without_visits));
  std::printf("# %llu trials, final %ld episodes of each\n# X offset_mm tries scored share\n",
              static_cast<unsigned long long>(trials), final_episodes);
  uint64_t tries = 0, scored = 0;
  for (const auto& [x, t] : by_x) {
    double lo = 0, hi = 0;
    offsets_of(x, lo, hi);
    std::printf("%d %.0f-%.0f %llu %llu %.2f\n", x, lo, hi, static_cast<unsigned long long>(t.tries),
                static_cast<unsigned long long>(t.scored), t.tries ? double(t.scored) / t.tries : 0.0);
    tries += t.tries;
    scored += t.scored;
  }
  std::printf("# all %llu %llu %.3f\n", static_cast<unsigned long long>(tries), static_cast<unsigned long long>(scored),
              tries ? double(scored) / tries : 0.0);
  return 0;
}
