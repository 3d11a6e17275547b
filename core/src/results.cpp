#include "texplore/core/results.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <type_traits>

#include "texplore/sdk/error.hpp"

namespace fs = std::filesystem;

namespace texplore {

namespace {
// Two-sided 95% Student t quantiles for 1..30 degrees of freedom.
double t95(size_t dof) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof == 0) return 0;
  if (dof <= 30) return table[dof - 1];
  return 1.96 + 2.4 / static_cast<double>(dof);  // close to the t quantile beyond 30
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}
}  // namespace

std::string json_number(double v) { return num(v); }

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

MeanCI mean_ci(const std::vector<double>& v) {
  MeanCI r;
  r.n = v.size();
  if (v.empty()) return r;
  double sum = 0;
  for (double x : v) sum += x;
  r.mean = sum / static_cast<double>(v.size());
  if (v.size() < 2) return r;
  double ss = 0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  r.half_width = t95(v.size() - 1) * sd / std::sqrt(static_cast<double>(v.size()));
  return r;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const fs::path p(path);
  std::error_code ec;
  if (p.has_parent_path()) {
    fs::create_directories(p.parent_path(), ec);
    if (ec) throw tx::Error(TX_ERR_STATE, p.parent_path().string() + ": cannot create folder: " + ec.message());
  }
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw tx::Error(TX_ERR_STATE, tmp + ": cannot write: " + std::strerror(errno));
  const size_t written = std::fwrite(content.data(), 1, content.size(), f);
  const bool flushed = std::fflush(f) == 0;
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (written != content.size() || !flushed || !closed) {
    std::remove(tmp.c_str());
    throw tx::Error(TX_ERR_STATE, path + ": write failed: " + std::strerror(err ? err : EIO));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw tx::Error(TX_ERR_STATE, path + ": cannot rename temporary file: " + std::strerror(e));
  }
}

std::string episodes_csv_header() {
  return "trial,episode,return,steps,terminated,wall_time_s,act_latency_median_us,act_latency_p99_us,"
         "act_latency_max_us,rollouts,model_updates,deadline_misses,cpu_time_s,peak_rss_mb,model_lag_max_ms\n";
}

std::string model_accuracy_csv(const std::vector<TrialResult>& trials) {
  std::ostringstream os;
  os << "trial,episode,step,variational_distance\n" << std::setprecision(10);
  for (const auto& t : trials)
    for (const auto& e : t.episodes)
      for (const auto& m : e.model_accuracy) os << e.trial << ',' << e.episode << ',' << m.step << ',' << m.distance << '\n';
  return os.str();
}

std::string strategies_csv(const std::vector<TrialResult>& trials) {
  // A strategy given as {name, params} has commas in its name: RFC 4180 quoting.
  auto cell = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::ostringstream os;
  os << "trial,episode,strategy,weight\n" << std::setprecision(17);
  for (const auto& t : trials)
    for (const auto& e : t.episodes)
      for (size_t i = 0; i < e.strategy_weights.size() && i < t.strategy_names.size(); ++i)
        os << e.trial << ',' << e.episode << ',' << cell(t.strategy_names[i]) << ',' << e.strategy_weights[i] << '\n';
  return os.str();
}

std::string action_uses_csv(const std::vector<TrialResult>& trials, const std::vector<std::string>& features,
                            const std::vector<std::string>& actions) {
  std::ostringstream os;
  os << "trial,episode,step,action";
  size_t width = features.size();
  if (width == 0)
    for (const auto& t : trials)
      for (const auto& e : t.episodes)
        for (const auto& u : e.action_uses) width = std::max(width, u.state.size());
  for (size_t i = 0; i < width; ++i) os << ',' << (i < features.size() ? features[i] : "s" + std::to_string(i));
  os << '\n' << std::setprecision(17);
  for (const auto& t : trials)
    for (const auto& e : t.episodes)
      for (const auto& u : e.action_uses) {
        os << e.trial << ',' << e.episode << ',' << u.step << ','
           << (u.action < actions.size() ? actions[u.action] : std::to_string(u.action));
        for (double x : u.state) os << ',' << x;
        os << '\n';
      }
  return os.str();
}

std::string episode_csv_row(const EpisodeRecord& r) {
  std::ostringstream os;
  os << std::setprecision(10) << r.trial << ',' << r.episode << ',' << r.episode_return << ',' << r.steps << ','
     << (r.terminated ? 1 : 0) << ',' << r.wall_time_s << ',' << r.latency_median_us << ',' << r.latency_p99_us
     << ',' << r.latency_max_us << ',' << r.rollouts << ',' << r.model_updates << ',' << r.deadline_misses
     << ',' << r.cpu_time_s << ',' << r.peak_rss_mb << ',' << r.model_lag_max_ms << '\n';
  return os.str();
}

FirstLast first_last_10(const std::vector<TrialResult>& all) {
  auto window_mean = [&](bool last) {
    std::vector<double> v;
    for (const auto& t : all) {
      if (t.failed || t.interrupted || t.episodes.empty()) continue;
      const size_t w = std::min<size_t>(10, t.episodes.size());
      const size_t begin = last ? t.episodes.size() - w : 0;
      double s = 0;
      for (size_t i = begin; i < begin + w; ++i) s += t.episodes[i].episode_return;
      v.push_back(s / static_cast<double>(w));
    }
    return mean_ci(v);
  };
  return {window_mean(false), window_mean(true)};
}

MeanCI cpu_time_per_trial(const std::vector<TrialResult>& all) {
  std::vector<double> cpu;
  for (const auto& t : all) {
    if (t.failed || t.interrupted) continue;
    double sum = 0;
    for (const auto& e : t.episodes) sum += e.cpu_time_s;
    if (sum > 0) cpu.push_back(sum);  // 0: written before the column existed
  }
  return mean_ci(cpu);
}

std::string summary_json(const Config& config, const std::vector<TrialResult>& all) {
  // A failed or interrupted trial's episodes are partial: averaged in, they
  // would bias every mean from the episode it stopped at on.
  std::vector<TrialResult> trials;
  for (const auto& t : all)
    if (!t.failed && !t.interrupted) trials.push_back(t);
  size_t episodes = 0;
  for (const auto& t : trials) episodes = std::max(episodes, t.episodes.size());
  std::ostringstream os;
  os << "{\n  \"name\": " << json_string(config.name) << ",\n  \"config_file\": " << json_string(config.file)
     << ",\n  \"trials\": " << all.size() << ",\n  \"episodes\": " << config.experiment.episodes
     << ",\n  \"failed_trials\": [";
  bool first = true;
  for (const auto& t : all) {
    if (!t.failed) continue;
    os << (first ? "" : ", ") << "{\"trial\": " << t.trial << ", \"error\": " << json_string(t.error) << "}";
    first = false;
  }
  os << "],\n  \"averaged_trials\": " << trials.size() << ", \"excluded_trials\": " << all.size() - trials.size()
     << ",\n  \"return_per_episode\": [\n";
  std::vector<double> cumulative(trials.size(), 0.0);
  for (size_t e = 0; e < episodes; ++e) {
    std::vector<double> v, c;
    for (size_t i = 0; i < trials.size(); ++i) {
      const auto& t = trials[i];
      if (e >= t.episodes.size()) continue;
      v.push_back(t.episodes[e].episode_return);
      cumulative[i] += t.episodes[e].episode_return;
      c.push_back(cumulative[i]);
    }
    const MeanCI m = mean_ci(v), cm = mean_ci(c);
    os << "    {\"episode\": " << e << ", \"mean\": " << num(m.mean) << ", \"ci95\": " << num(m.half_width)
       << ", \"n\": " << m.n << ", \"cumulative_mean\": " << num(cm.mean)
       << ", \"cumulative_ci95\": " << num(cm.half_width) << "}" << (e + 1 < episodes ? ",\n" : "\n");
  }
  os << "  ],\n";
  // Time to threshold: the first episode whose trailing plot.window mean
  // return reaches the threshold, per trial.
  os << "  \"threshold\": " << num(config.experiment.threshold) << ",\n";
  if (std::isfinite(config.experiment.threshold)) {
    const size_t w = std::max<uint32_t>(1, config.plot.window);
    std::vector<double> ep, st, wall;
    for (const auto& t : trials) {
      double sum = 0, steps = 0, secs = 0;
      for (size_t e = 0; e < t.episodes.size(); ++e) {
        sum += t.episodes[e].episode_return;
        if (e >= w) sum -= t.episodes[e - w].episode_return;
        steps += t.episodes[e].steps;
        secs += t.episodes[e].wall_time_s;
        const double mean = sum / static_cast<double>(std::min(w, e + 1));
        if (mean >= config.experiment.threshold) {
          ep.push_back(static_cast<double>(e + 1));
          st.push_back(steps);
          wall.push_back(secs);
          break;
        }
      }
    }
    const MeanCI a = mean_ci(ep), b = mean_ci(st), c = mean_ci(wall);
    os << "  \"time_to_threshold\": {\"window\": " << w << ", \"reached\": " << ep.size()
       << ", \"trials\": " << trials.size() << ", \"episodes_mean\": " << num(ep.empty() ? NAN : a.mean)
       << ", \"episodes_ci95\": " << num(ep.empty() ? NAN : a.half_width)
       << ", \"steps_mean\": " << num(ep.empty() ? NAN : b.mean)
       << ", \"steps_ci95\": " << num(ep.empty() ? NAN : b.half_width)
       << ", \"wall_time_s_mean\": " << num(ep.empty() ? NAN : c.mean)
       << ", \"wall_time_s_ci95\": " << num(ep.empty() ? NAN : c.half_width) << "},\n";
  } else {
    os << "  \"time_to_threshold\": null,\n";
  }
  const FirstLast fl = first_last_10(trials);
  const MeanCI& f10 = fl.first10;
  const MeanCI& l10 = fl.last10;
  std::vector<double> cum;
  for (const auto& t : trials) {
    double s = 0;
    for (const auto& e : t.episodes) s += e.episode_return;
    if (!t.episodes.empty()) cum.push_back(s);
  }
  const MeanCI c = mean_ci(cum);
  os << "  \"first10_mean\": " << num(f10.mean) << ", \"first10_ci95\": " << num(f10.half_width) << ",\n"
     << "  \"last10_mean\": " << num(l10.mean) << ", \"last10_ci95\": " << num(l10.half_width) << ",\n"
     << "  \"cumulative_return_mean\": " << num(c.mean) << ", \"cumulative_return_ci95\": " << num(c.half_width)
     << ",\n";
  // What the run cost: CPU seconds per trial, the largest peak memory an
  // episode ended with, the longest wait of an experience for the model.
  double rss = 0, lag = 0;
  for (const auto& t : trials)
    for (const auto& e : t.episodes) {
      rss = std::max(rss, e.peak_rss_mb);
      lag = std::max(lag, e.model_lag_max_ms);
    }
  const MeanCI cc = cpu_time_per_trial(trials);
  os << "  \"cost\": {\"cpu_time_s_per_trial_mean\": " << num(cc.mean)
     << ", \"cpu_time_s_per_trial_ci95\": " << num(cc.half_width) << ", \"peak_rss_mb_max\": " << num(rss)
     << ", \"model_lag_max_ms\": " << num(lag) << "}\n}\n";
  return os.str();
}


// ---- per-trial files --------------------------------------------------------

namespace {

// The runner may record visits in EpisodeRecord::visits (a list of
// {state, count}); until it does, trials simply carry none.
template <class E, class = void>
struct has_visits : std::false_type {};
template <class E>
struct has_visits<E, std::void_t<decltype(std::declval<const E&>().visits)>> : std::true_type {};

template <class E>
std::vector<StateCount> visits_of(const E& e) {
  std::vector<StateCount> out;
  if constexpr (has_visits<E>::value) {
    for (const auto& v : e.visits) {
      StateCount c;
      c.state.assign(v.state.begin(), v.state.end());
      c.count = v.count;
      out.push_back(std::move(c));
    }
  } else {
    (void)e;
  }
  return out;
}

std::string full(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

const char* kTrialMagic = "# texplore trial v1";

[[noreturn]] void bad_file(const std::string& origin, size_t line, const std::string& why) {
  throw tx::Error(TX_ERR_STATE, origin + ":" + std::to_string(line) + ": " + why);
}

std::string unquote(const std::string& s, const std::string& origin, size_t line) {
  if (s.size() < 2 || s.front() != '"' || s.back() != '"') bad_file(origin, line, "expected a quoted string");
  std::string out;
  for (size_t i = 1; i + 1 < s.size(); ++i) {
    char c = s[i];
    if (c != '\\') {
      out += c;
      continue;
    }
    if (++i + 1 > s.size() - 1) bad_file(origin, line, "bad escape");
    switch (s[i]) {
      case 'n': out += '\n'; break;
      case 't': out += '\t'; break;
      case 'u': {
        if (i + 4 >= s.size()) bad_file(origin, line, "bad escape");
        out += static_cast<char>(std::strtol(s.substr(i + 1, 4).c_str(), nullptr, 16));
        i += 4;
        break;
      }
      default: out += s[i];
    }
  }
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return out;
}

bool to_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == 0;
}

bool to_u64(const std::string& s, uint64_t& v) {
  if (s.empty() || s[0] == '-') return false;
  char* end = nullptr;
  v = std::strtoull(s.c_str(), &end, 10);
  return end && *end == 0;
}

// Columns of an episode row, by name, into a record.
bool set_column(EpisodeRecord& r, const std::string& name, const std::string& value) {
  double d = 0;
  uint64_t u = 0;
  if (name == "return" || name == "wall_time_s" || name == "act_latency_median_us" ||
      name == "act_latency_p99_us" || name == "act_latency_max_us" || name == "cpu_time_s" ||
      name == "peak_rss_mb" || name == "model_lag_max_ms") {
    if (!to_double(value, d)) return false;
    if (name == "return") r.episode_return = d;
    else if (name == "wall_time_s") r.wall_time_s = d;
    else if (name == "cpu_time_s") r.cpu_time_s = d;
    else if (name == "peak_rss_mb") r.peak_rss_mb = d;
    else if (name == "model_lag_max_ms") r.model_lag_max_ms = d;
    else if (name == "act_latency_median_us") r.latency_median_us = d;
    else if (name == "act_latency_p99_us") r.latency_p99_us = d;
    else r.latency_max_us = d;
    return true;
  }
  if (name == "trial" || name == "episode" || name == "steps" || name == "terminated" || name == "rollouts" ||
      name == "model_updates" || name == "deadline_misses") {
    if (!to_u64(value, u)) return false;
    if (name == "trial") r.trial = static_cast<uint32_t>(u);
    else if (name == "episode") r.episode = static_cast<uint32_t>(u);
    else if (name == "steps") r.steps = static_cast<uint32_t>(u);
    else if (name == "terminated") r.terminated = u != 0;
    else if (name == "rollouts") r.rollouts = u;
    else if (name == "model_updates") r.model_updates = u;
    else r.deadline_misses = u;
    return true;
  }
  return true;  // a column this version does not know
}

}  // namespace

std::string trial_file_name(uint32_t trial) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "trial-%04u.csv", trial);
  return buf;
}

TrialRecord trial_record(const TrialResult& result, const std::string& worker) {
  TrialRecord rec;
  rec.result = result;
  rec.worker = worker;
  bool any = false;
  std::vector<std::vector<StateCount>> visits;
  for (const auto& e : result.episodes) {
    visits.push_back(visits_of(e));
    any = any || !visits.back().empty();
  }
  if (any) rec.visits = std::move(visits);
  return rec;
}

std::string trial_file_text(const TrialRecord& rec) {
  const TrialResult& r = rec.result;
  std::ostringstream os;
  os << kTrialMagic << "\n"
     << "trial " << r.trial << "\nseed " << r.seed << "\nstatus " << (r.failed ? "failed" : "ok") << "\nerror "
     << json_string(r.error) << "\nworker " << json_string(rec.worker) << "\nepisodes " << r.episodes.size()
     << "\ncolumns " << episodes_csv_header();
  for (const auto& e : r.episodes) {
    os << "e " << e.trial << ',' << e.episode << ',' << full(e.episode_return) << ',' << e.steps << ','
       << (e.terminated ? 1 : 0) << ',' << full(e.wall_time_s) << ',' << full(e.latency_median_us) << ','
       << full(e.latency_p99_us) << ',' << full(e.latency_max_us) << ',' << e.rollouts << ',' << e.model_updates
       << ',' << e.deadline_misses << ',' << full(e.cpu_time_s) << ',' << full(e.peak_rss_mb) << ','
       << full(e.model_lag_max_ms) << '\n';
  }
  for (size_t ep = 0; ep < rec.visits.size(); ++ep) {
    for (const auto& v : rec.visits[ep]) {
      os << "v " << ep << ' ' << v.count;
      for (int64_t x : v.state) os << ' ' << x;
      os << '\n';
    }
  }
  for (size_t ep = 0; ep < r.episodes.size(); ++ep)
    for (const auto& m : r.episodes[ep].model_accuracy) os << "a " << ep << ' ' << m.step << ' ' << full(m.distance) << '\n';
  for (const auto& name : r.strategy_names) os << "strategy " << json_string(name) << '\n';
  for (size_t ep = 0; ep < r.episodes.size(); ++ep) {
    if (r.episodes[ep].strategy_weights.empty()) continue;
    os << "w " << ep;
    for (double w : r.episodes[ep].strategy_weights) os << ' ' << full(w);
    os << '\n';
  }
  for (size_t ep = 0; ep < r.episodes.size(); ++ep)
    for (const auto& u : r.episodes[ep].action_uses) {
      os << "u " << ep << ' ' << u.step << ' ' << u.action;
      for (double x : u.state) os << ' ' << full(x);
      os << '\n';
    }
  os << "end\n";
  return os.str();
}

TrialRecord parse_trial_file(const std::string& text, const std::string& origin) {
  TrialRecord rec;
  TrialResult& r = rec.result;
  std::istringstream in(text);
  std::string line;
  size_t n = 0;
  std::vector<std::string> columns;
  uint64_t declared = 0;
  bool ended = false, have_trial = false;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != kTrialMagic) bad_file(origin, n, "not a texplore trial file");
      continue;
    }
    if (ended) bad_file(origin, n, "text after 'end'");
    if (line == "end") {
      ended = true;
      continue;
    }
    const size_t sp = line.find(' ');
    const std::string key = line.substr(0, sp);
    const std::string rest = sp == std::string::npos ? "" : line.substr(sp + 1);
    uint64_t u = 0;
    if (key == "trial") {
      if (!to_u64(rest, u)) bad_file(origin, n, "bad trial number");
      r.trial = static_cast<uint32_t>(u);
      have_trial = true;
    } else if (key == "seed") {
      if (!to_u64(rest, u)) bad_file(origin, n, "bad seed");
      r.seed = u;
    } else if (key == "status") {
      if (rest != "ok" && rest != "failed") bad_file(origin, n, "status must be ok or failed");
      r.failed = rest == "failed";
    } else if (key == "error") {
      r.error = unquote(rest, origin, n);
    } else if (key == "worker") {
      rec.worker = unquote(rest, origin, n);
    } else if (key == "episodes") {
      if (!to_u64(rest, declared)) bad_file(origin, n, "bad episode count");
    } else if (key == "columns") {
      columns = split(rest, ',');
    } else if (key == "e") {
      const auto cells = split(rest, ',');
      if (columns.empty() || cells.size() != columns.size())
        bad_file(origin, n, "episode row with " + std::to_string(cells.size()) + " columns, expected " +
                                std::to_string(columns.size()));
      EpisodeRecord e;
      for (size_t i = 0; i < cells.size(); ++i)
        if (!set_column(e, columns[i], cells[i])) bad_file(origin, n, "bad " + columns[i] + " '" + cells[i] + "'");
      r.episodes.push_back(e);
    } else if (key == "v") {
      std::istringstream vs(rest);
      uint64_t ep = 0, count = 0;
      if (!(vs >> ep >> count) || ep >= declared) bad_file(origin, n, "bad visit line");
      StateCount c;
      c.count = count;
      for (int64_t x; vs >> x;) c.state.push_back(x);
      if (rec.visits.size() < declared) rec.visits.resize(declared);
      rec.visits[ep].push_back(std::move(c));
    } else if (key == "a") {
      std::istringstream as(rest);
      uint64_t ep = 0;
      AccuracyPoint m;
      if (!(as >> ep >> m.step >> m.distance) || ep >= r.episodes.size()) bad_file(origin, n, "bad model accuracy line");
      r.episodes[ep].model_accuracy.push_back(m);
    } else if (key == "strategy") {
      r.strategy_names.push_back(unquote(rest, origin, n));
    } else if (key == "w") {
      // An episode's report from a trial's own process carries the weights
      // without the names; a whole trial's file has both, and they must agree.
      std::istringstream ws(rest);
      uint64_t ep = 0;
      if (!(ws >> ep) || ep >= r.episodes.size()) bad_file(origin, n, "bad strategy weights line");
      std::vector<double>& w = r.episodes[ep].strategy_weights;
      w.clear();
      for (std::string x; ws >> x;) {
        double v = 0;
        if (!tx::parse::real(x, v)) bad_file(origin, n, "bad weight '" + x + "' in a strategy weights line");
        w.push_back(v);
      }
      if (!r.strategy_names.empty() && w.size() != r.strategy_names.size())
        bad_file(origin, n, "strategy weights line with " + std::to_string(w.size()) + " weights, expected " +
                                std::to_string(r.strategy_names.size()) + " (one per strategy line)");
    } else if (key == "u") {
      std::istringstream us(rest);
      uint64_t ep = 0;
      ActionUse use;
      if (!(us >> ep >> use.step >> use.action) || ep >= r.episodes.size()) bad_file(origin, n, "bad action use line");
      for (std::string x; us >> x;) {
        double v = 0;
        if (!tx::parse::real(x, v)) bad_file(origin, n, "bad state value '" + x + "' in an action use line");
        use.state.push_back(v);
      }
      r.episodes[ep].action_uses.push_back(std::move(use));
    } else {
      bad_file(origin, n, "unknown line '" + key + "'");
    }
  }
  if (!ended) bad_file(origin, n, "truncated (no 'end' line)");
  if (!have_trial) bad_file(origin, n, "no trial number");
  if (declared != r.episodes.size())
    bad_file(origin, n, "declares " + std::to_string(declared) + " episodes but has " +
                            std::to_string(r.episodes.size()));
  return rec;
}

std::vector<TrialResult> parse_episodes_csv(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string line;
  size_t n = 0;
  std::vector<std::string> columns;
  std::map<uint32_t, TrialResult> trials;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (columns.empty()) {
      columns = split(line, ',');
      continue;
    }
    const auto cells = split(line, ',');
    if (cells.size() != columns.size()) bad_file(origin, n, "row has a different number of columns than the header");
    EpisodeRecord e;
    for (size_t i = 0; i < cells.size(); ++i)
      if (!set_column(e, columns[i], cells[i])) bad_file(origin, n, "bad " + columns[i] + " '" + cells[i] + "'");
    TrialResult& t = trials[e.trial];
    t.trial = e.trial;
    t.episodes.push_back(e);
  }
  std::vector<TrialResult> out;
  for (auto& kv : trials) out.push_back(std::move(kv.second));
  return out;
}

}  // namespace texplore
