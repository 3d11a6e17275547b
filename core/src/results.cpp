#include "texplore/core/results.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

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
}  // namespace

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
         "act_latency_max_us,rollouts,model_updates,deadline_misses\n";
}

std::string episode_csv_row(const EpisodeRecord& r) {
  std::ostringstream os;
  os << std::setprecision(10) << r.trial << ',' << r.episode << ',' << r.episode_return << ',' << r.steps << ','
     << (r.terminated ? 1 : 0) << ',' << r.wall_time_s << ',' << r.latency_median_us << ',' << r.latency_p99_us
     << ',' << r.latency_max_us << ',' << r.rollouts << ',' << r.model_updates << ',' << r.deadline_misses
     << '\n';
  return os.str();
}

std::string summary_json(const Config& config, const std::vector<TrialResult>& trials) {
  size_t episodes = 0;
  for (const auto& t : trials) episodes = std::max(episodes, t.episodes.size());
  std::ostringstream os;
  os << "{\n  \"name\": " << json_string(config.name) << ",\n  \"config_file\": " << json_string(config.file)
     << ",\n  \"trials\": " << trials.size() << ",\n  \"episodes\": " << config.experiment.episodes
     << ",\n  \"failed_trials\": [";
  bool first = true;
  for (const auto& t : trials) {
    if (!t.failed) continue;
    os << (first ? "" : ", ") << "{\"trial\": " << t.trial << ", \"error\": " << json_string(t.error) << "}";
    first = false;
  }
  os << "],\n  \"return_per_episode\": [\n";
  std::vector<double> cumulative(trials.size(), 0.0);
  for (size_t e = 0; e < episodes; ++e) {
    std::vector<double> v;
    for (const auto& t : trials)
      if (e < t.episodes.size()) v.push_back(t.episodes[e].episode_return);
    const MeanCI m = mean_ci(v);
    os << "    {\"episode\": " << e << ", \"mean\": " << num(m.mean) << ", \"ci95\": " << num(m.half_width)
       << ", \"n\": " << m.n << "}" << (e + 1 < episodes ? ",\n" : "\n");
  }
  os << "  ],\n";
  // First-10 vs last-10 episode means, per trial, then across trials.
  auto window_mean = [&](bool last) {
    std::vector<double> v;
    for (const auto& t : trials) {
      if (t.episodes.empty()) continue;
      const size_t w = std::min<size_t>(10, t.episodes.size());
      const size_t begin = last ? t.episodes.size() - w : 0;
      double s = 0;
      for (size_t i = begin; i < begin + w; ++i) s += t.episodes[i].episode_return;
      v.push_back(s / static_cast<double>(w));
    }
    return mean_ci(v);
  };
  const MeanCI f10 = window_mean(false), l10 = window_mean(true);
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
     << "\n}\n";
  return os.str();
}

}  // namespace texplore
