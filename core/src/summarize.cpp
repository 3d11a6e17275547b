#include "texplore/core/summarize.hpp"

#include <cmath>
#include <map>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "result_folder.hpp"
#include "texplore/core/welch_test.hpp"
#include "texplore/sdk/error.hpp"

namespace fs = std::filesystem;

namespace texplore {
namespace {

uint32_t parse_count(const std::string& s, const std::string& whole) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
    throw tx::Error(TX_ERR_INVALID_ARGUMENT,
                    "--episodes '" + whole + "': expected A-B, A-, A or last:N with whole numbers >= 1");
  const unsigned long v = std::stoul(s);
  if (v == 0)
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, "--episodes '" + whole + "': episodes are counted from 1");
  return static_cast<uint32_t>(v);
}

std::string without_trailing_slashes(std::string dir) {
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Three significant digits, and no false precision below 0.0001.
std::string p_text(double p) {
  if (p < 0.0001) return "< 0.0001";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", p);
  return buf;
}

}  // namespace

EpisodeRange parse_episode_range(const std::string& text) {
  EpisodeRange r;
  if (text.rfind("last:", 0) == 0) {
    // Encoded as first = 0: resolved per run once its length is known.
    r.first = 0;
    r.last = parse_count(text.substr(5), text);
    return r;
  }
  const size_t dash = text.find('-');
  if (dash == std::string::npos) {
    r.first = r.last = parse_count(text, text);
    return r;
  }
  r.first = parse_count(text.substr(0, dash), text);
  r.last = dash + 1 == text.size() ? 0 : parse_count(text.substr(dash + 1), text);
  if (r.last != 0 && r.last < r.first)
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, "--episodes '" + text + "': the range ends before it starts");
  return r;
}

std::vector<RunSummary> summarize_experiment(const std::string& dir_in, const std::string& range_text) {
  const EpisodeRange range = parse_episode_range(range_text);
  const std::string dir = without_trailing_slashes(dir_in);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw tx::Error(TX_ERR_NOT_FOUND, dir + ": no such folder");
  std::vector<RunSummary> out;
  size_t longest = 0;
  for (const ResultRun& run : load_result_runs(dir)) {
    if (run.trials.empty()) continue;
    size_t episodes = 0;
    for (const auto& t : run.trials) episodes = std::max(episodes, t.result.episodes.size());
    longest = std::max(longest, episodes);
    RunSummary s;
    s.name = run.name;
    if (range.first == 0) {  // last:N
      s.last = static_cast<uint32_t>(episodes);
      s.first = range.last >= episodes ? 1 : static_cast<uint32_t>(episodes - range.last + 1);
    } else {
      s.first = range.first;
      s.last = range.last == 0 ? static_cast<uint32_t>(episodes) : range.last;
    }
    if (s.first > episodes || s.first > s.last) continue;
    std::vector<double> ret, steps;
    for (const auto& t : run.trials) {
      const auto& e = t.result.episodes;
      if (e.size() < s.last) {
        ++s.skipped;
        continue;
      }
      double r = 0, n = 0;
      for (uint32_t i = s.first - 1; i < s.last; ++i) r += e[i].episode_return, n += e[i].steps;
      const double count = static_cast<double>(s.last - s.first + 1);
      ret.push_back(r / count);
      steps.push_back(n / count);
    }
    s.trials = ret.size();
    s.episode_return = mean_ci(ret);
    s.trial_returns = ret;
    s.steps = mean_ci(steps);
    out.push_back(s);
  }
  if (longest == 0)
    throw tx::Error(TX_ERR_NOT_FOUND, dir + ": no results (no trials saved yet; run 'texplore run' or "
                                            "'texplore sweep' first)");
  if (out.empty())
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, dir + ": --episodes '" + range_text + "': the runs have at most " +
                                                 std::to_string(longest) + " episodes");
  return out;
}

std::vector<RunSummary> summarize_experiments(const std::vector<std::string>& dirs, const std::string& range_text) {
  std::vector<RunSummary> runs;
  for (const std::string& dir : dirs) {
    std::vector<RunSummary> of_folder = summarize_experiment(dir, range_text);
    const std::string folder = fs::path(without_trailing_slashes(dir)).filename().string();
    if (dirs.size() > 1)
      for (RunSummary& s : of_folder)
        if (s.name != folder) s.name = folder + "/" + s.name;
    runs.insert(runs.end(), of_folder.begin(), of_folder.end());
  }
  return runs;
}

void compare_against(std::vector<RunSummary>& runs, const std::string& reference, const std::string& dir) {
  const RunSummary* ref = nullptr;
  std::string names;
  for (const RunSummary& s : runs) {
    if (s.name == reference) {
      if (ref)
        throw tx::Error(TX_ERR_INVALID_ARGUMENT, dir + ": --against '" + reference +
                                                     "': two runs of that name (give the folders different names)");
      ref = &s;
    }
    names += (names.empty() ? "" : ", ") + s.name;
  }
  if (!ref)
    throw tx::Error(TX_ERR_NOT_FOUND, dir + ": --against '" + reference + "': no run of that name with episodes "
                                          "in the range (runs: " + names + ")");
  const std::vector<double> reference_returns = ref->trial_returns;
  const double reference_mean = ref->episode_return.mean;
  for (RunSummary& s : runs) {
    if (s.name == reference) continue;
    s.compared = true;
    s.difference = s.episode_return.mean - reference_mean;
    s.p_value = welch_test(s.trial_returns, reference_returns).p;
  }
}

std::string summary_table(const std::vector<RunSummary>& runs) {
  bool compared = false;
  std::string reference;
  for (const RunSummary& s : runs) compared = compared || s.compared;
  if (compared)
    for (const RunSummary& s : runs)
      if (!s.compared) reference = s.name;
  std::ostringstream os;
  os << "| run | episodes | trials | mean return | 95% CI | mean steps | 95% CI |";
  if (compared) os << " vs " << reference << " | p (Welch) |";
  os << "\n| --- | --- | --- | --- | --- | --- | --- |" << (compared ? " --- | --- |" : "") << "\n";
  for (const RunSummary& s : runs) {
    os << "| " << s.name << " | " << s.first;
    if (s.last != s.first) os << "–" << s.last;
    os << " | " << s.trials;
    if (s.skipped) os << " (" << s.skipped << " shorter left out)";
    os << " | " << fixed(s.episode_return.mean, 2) << " | ± " << fixed(s.episode_return.half_width, 2) << " | "
       << fixed(s.steps.mean, 1) << " | ± " << fixed(s.steps.half_width, 1) << " |";
    if (compared) {
      if (!s.compared)
        os << " reference | |";
      else
        os << " " << (s.difference >= 0 ? "+" : "") << fixed(s.difference, 2) << " | "
           << (std::isnan(s.p_value) ? std::string("n/a") : p_text(s.p_value)) << " |";
    }
    os << "\n";
  }
  return os.str();
}

std::string model_accuracy_table(const std::string& dir_in) {
  const std::string dir = without_trailing_slashes(dir_in);
  std::ostringstream os;
  bool any = false;
  for (const ResultRun& run : load_result_runs(dir)) {
    const auto by_step = accuracy_by_step(run);
    if (by_step.empty()) continue;
    if (!any)
      os << "| run | step | trials | mean variational distance | 95% CI |\n| --- | --- | --- | --- | --- |\n";
    any = true;
    for (const auto& [step, d] : by_step) {
      const MeanCI ci = mean_ci(d);
      os << "| " << run.name << " | " << step << " | " << d.size() << " | " << fixed(ci.mean, 4) << " | ± "
         << fixed(ci.half_width, 4) << " |\n";
    }
  }
  return os.str();
}

}  // namespace texplore
