#include "texplore/core/summarize.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "result_folder.hpp"
#include "texplore/core/param_tree.hpp"
#include "texplore/core/welch_test.hpp"
#include "texplore/sdk/params.hpp"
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

// A run's name in a table of several folders: FOLDER/RUN, unless the
// folder is that one run.
std::string run_label(const std::string& dir, const std::string& run, size_t folders) {
  const std::string folder = fs::path(without_trailing_slashes(dir)).filename().string();
  return folders > 1 && run != folder ? folder + "/" + run : run;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The episode a range ends at for a run of `episodes` episodes (0: the range
// starts after the run's end).
uint32_t last_episode_of(const EpisodeRange& range, size_t episodes) {
  if (range.first == 0 || range.last == 0) return static_cast<uint32_t>(episodes);  // last:N, A-
  return range.first > episodes ? 0 : range.last;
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
    s.last = last_episode_of(range, episodes);
    if (range.first == 0)  // last:N
      s.first = range.last >= episodes ? 1 : static_cast<uint32_t>(episodes - range.last + 1);
    else
      s.first = range.first;
    if (s.last == 0 || s.first > s.last) continue;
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
    for (RunSummary& s : of_folder) s.name = run_label(dir, s.name, dirs.size());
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

namespace {

// Eq. 23's beta for a run: LEO's own parameter from its resolved config.
double leo_beta(const ResultRun& run) {
  if (!run.have_config || run.config.explorer.name != "leo" || !run.config.explorer.params) return std::nan("");
  const ParamNode* b = run.config.explorer.params->get("beta");
  double beta = 0;
  if (!b || b->type != TX_NODE_SCALAR || !tx::parse::real(b->scalar, beta) || !(beta > 0)) return std::nan("");
  return beta;
}

// Eq. 23: P(e) = exp(beta (w_e - min w)) / sum_j exp(beta (w_j - min w)). The
// shift by max w instead gives the same P and cannot overflow.
std::vector<double> eq23_chances(const std::vector<double>& w, double beta) {
  const double top = *std::max_element(w.begin(), w.end());
  std::vector<double> p(w.size());
  double total = 0;
  for (size_t e = 0; e < w.size(); ++e) total += p[e] = std::exp(beta * (w[e] - top));
  for (double& x : p) x /= total;
  return p;
}

bool is_feature_strategy(const std::string& name) { return name.rfind("max:", 0) == 0 || name.rfind("min:", 0) == 0; }

}  // namespace

std::vector<StrategySummary> summarize_strategies(const std::vector<std::string>& dirs, const std::string& range_text,
                                                  double beta_given, const std::vector<std::string>& group_prefixes) {
  auto in_group = [&](const std::string& name) {
    return std::any_of(group_prefixes.begin(), group_prefixes.end(),
                       [&](const std::string& p) { return name.rfind(p, 0) == 0; });
  };
  std::string patterns;  // "vanir_* or max:*"
  for (size_t i = 0; i < group_prefixes.size(); ++i) patterns += (i ? " or " : "") + group_prefixes[i] + "*";
  const EpisodeRange range = parse_episode_range(range_text);
  std::vector<StrategySummary> out;
  for (const std::string& dir_in : dirs) {
    const std::string dir = without_trailing_slashes(dir_in);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw tx::Error(TX_ERR_NOT_FOUND, dir + ": no such folder");
    for (const ResultRun& run : load_result_runs(dir)) {
      const std::vector<std::string>* names = nullptr;
      size_t episodes = 0;
      for (const auto& t : run.trials) {
        episodes = std::max(episodes, t.result.episodes.size());
        if (t.result.strategy_names.empty()) continue;
        if (names && *names != t.result.strategy_names)
          throw tx::Error(TX_ERR_INVALID_ARGUMENT, dir + ": run '" + run.name + "': trial " +
                                                       std::to_string(t.result.trial) +
                                                       " names other strategies than the run's other trials");
        names = &t.result.strategy_names;
      }
      if (!names) continue;
      StrategySummary s;
      s.name = run_label(dir, run.name, dirs.size());
      s.episode = last_episode_of(range, episodes);
      s.beta = std::isnan(beta_given) ? leo_beta(run) : beta_given;
      if (s.episode == 0) continue;
      const size_t n = names->size();
      std::vector<std::vector<double>> weights(n), chances(n + 2);  // + features, + group
      for (const auto& t : run.trials) {
        const auto& e = t.result.episodes;
        if (e.size() < s.episode || e[s.episode - 1].strategy_weights.size() != n) {
          ++s.skipped;
          continue;
        }
        const std::vector<double>& w = e[s.episode - 1].strategy_weights;
        const std::vector<double> p = std::isnan(s.beta) ? std::vector<double>(n, 0) : eq23_chances(w, s.beta);
        double features = 0, group = 0;
        for (size_t i = 0; i < n; ++i) {
          weights[i].push_back(w[i]);
          chances[i].push_back(p[i]);
          if (is_feature_strategy((*names)[i])) features += p[i];
          if (in_group((*names)[i])) group += p[i];
        }
        chances[n].push_back(features);
        chances[n + 1].push_back(group);
      }
      s.trials = chances[n].size();
      if (s.trials == 0) continue;
      auto row = [&](const std::string& name, const std::vector<double>& w, const std::vector<double>& p) {
        StrategyRow r;
        r.strategy = name;
        if (!w.empty()) r.weight = mean_ci(w);
        r.chance = mean_ci(p).mean;
        r.chance_min = *std::min_element(p.begin(), p.end());
        r.chance_max = *std::max_element(p.begin(), p.end());
        return r;
      };
      for (size_t i = 0; i < n; ++i) s.rows.push_back(row((*names)[i], weights[i], chances[i]));
      if (std::any_of(names->begin(), names->end(), is_feature_strategy)) {
        s.rows.push_back(row("all max:/min: feature strategies", {}, chances[n]));
        s.rows.back().group = true;
      }
      if (!group_prefixes.empty()) {
        if (!std::any_of(names->begin(), names->end(), in_group))
          throw tx::Error(TX_ERR_NOT_FOUND, dir + ": run '" + run.name + "': --group: no strategy is named " +
                                                patterns + " (it has " + join(*names) + ")");
        s.rows.push_back(row("strategies named " + patterns, {}, chances[n + 1]));
        s.rows.back().group = true;
      }
      out.push_back(std::move(s));
    }
  }
  if (out.empty())
    throw tx::Error(TX_ERR_NOT_FOUND, join(dirs) + ": --strategies: no run has strategy weights" +
                                          (range.first == 0 || range.last == 0
                                               ? std::string()
                                               : " after episode " + std::to_string(range.last)) +
                                          " (they come from an explorer with the strategies extension, such as "
                                          "leo)");
  return out;
}

std::string strategies_table(const std::vector<StrategySummary>& runs) {
  // Chances below 0.001 keep their order of magnitude: "1.2e-27", not "0.000".
  auto chance = [](double p) {
    char buf[32];
    std::snprintf(buf, sizeof buf, p != 0 && p < 0.001 ? "%.2g" : "%.3f", p);
    return std::string(buf);
  };
  std::ostringstream os;
  os << "| run | after episode | trials | strategy | mean weight | 95% CI | Eq. 23 chance (beta) | by trial |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const StrategySummary& s : runs)
    for (const StrategyRow& r : s.rows) {
      os << "| " << s.name << " | " << s.episode << " | " << s.trials;
      if (s.skipped) os << " (" << s.skipped << " without weights left out)";
      os << " | " << r.strategy << " | ";
      if (r.group)
        os << " | ";
      else
        os << fixed(r.weight.mean, 3) << " | ± " << fixed(r.weight.half_width, 3);
      if (std::isnan(s.beta))
        os << " | n/a (give --beta) | |\n";
      else
        os << " | " << chance(r.chance) << " (" << s.beta << ") | " << chance(r.chance_min) << "–"
           << chance(r.chance_max) << " |\n";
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
