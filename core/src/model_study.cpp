// `texplore model-study` (texplore/core/model_study.hpp).
#include "texplore/core/model_study.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "gnuplot.hpp"
#include "texplore/core/config.hpp"
#include "texplore/core/results.hpp"
#include "texplore/core/runner.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/core/sweep.hpp"
#include "texplore/sdk.hpp"

namespace fs = std::filesystem;

namespace texplore {

namespace {

struct DataSet {
  std::vector<tx::Experience> train, test;
};

// Experiences of the uniform random policy from `env`, `count` of them, its
// episodes reset from seed stream `stream` (actions drawn from the same).
std::vector<tx::Experience> random_policy_data(const tx::Object& env_obj, uint32_t history, uint32_t count,
                                               uint32_t episode_steps, uint64_t stream) {
  tx::EnvRef env(env_obj);
  const tx::EnvSpec spec = env.spec();
  const uint32_t n = spec.num_features(), A = spec.num_actions();
  tx::Rng rng(stream);
  std::vector<tx::Experience> out;
  out.reserve(count);
  std::vector<double> s(n), next(n);
  for (uint64_t episode = 0; out.size() < count; ++episode) {
    env.reset(tx::derive_seed(stream, episode + 1), s.data());
    std::vector<uint32_t> h;
    for (uint32_t t = 0; t < episode_steps && out.size() < count; ++t) {
      const uint32_t a = rng.index(A);
      const tx::StepResult r = env.step(a, next.data());
      tx::Experience x;
      x.state = s;
      x.history = h;
      x.action = a;
      x.next_state = next;
      x.reward = r.reward;
      x.terminal = r.terminated;
      out.push_back(std::move(x));
      if (history > 0) {
        h.insert(h.begin(), a);
        if (h.size() > history) h.pop_back();
      }
      if (r.terminated || r.truncated) break;
      s.swap(next);
    }
  }
  return out;
}

struct Score {
  double state_error = 0, reward_error = 0, unknown_share = 0;
};

// The model's prediction for one experience: per feature the most likely
// value of an integer feature and the expected value of a continuous one
// (a regression forest's members each give one value, so the joint's most
// likely outcome is a tie among them), and the expected reward. False when
// the model has no prediction.
bool predict(const tx::ModelRef& model, const tx::EnvSpec& spec, const tx::Experience& x,
             std::vector<double>& next, double& reward, std::vector<double>& buf, tx::Rng& rng) {
  const uint32_t n = spec.num_features();
  const uint32_t hl = static_cast<uint32_t>(x.history.size());
  uint32_t count = 0;
  std::vector<std::map<double, double>> marginal(n);
  std::vector<double> mean(n, 0.0);
  reward = 0;
  if (model.distribution(x.state.data(), x.history.data(), hl, x.action, n, buf, count)) {
    if (count == 0) return false;
    const uint32_t w = n + 3;
    double total = 0;
    for (uint32_t o = 0; o < count; ++o) {
      const double p = buf[o * w];
      total += p;
      reward += p * buf[o * w + 1];
      for (uint32_t i = 0; i < n; ++i) {
        mean[i] += p * buf[o * w + 3 + i];
        marginal[i][buf[o * w + 3 + i]] += p;
      }
    }
    if (total > 0) {
      reward /= total;
      for (double& m : mean) m /= total;
    }
  } else {  // no distribution offered: 64 draws stand in for it
    constexpr int kDraws = 64;
    std::vector<double> s(n);
    int known = 0;
    for (int d = 0; d < kDraws; ++d) {
      double r = 0;
      bool term = false;
      if (!model.sample(x.state.data(), x.history.data(), hl, x.action, rng, s.data(), r, term)) continue;
      ++known;
      reward += r;
      for (uint32_t i = 0; i < n; ++i) {
        mean[i] += s[i];
        marginal[i][s[i]] += 1;
      }
    }
    if (known == 0) return false;
    reward /= known;
    for (double& m : mean) m /= known;
  }
  next.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    if (!spec.features[i].is_integer) {
      next[i] = mean[i];
      continue;
    }
    double best = -1;
    for (const auto& [v, p] : marginal[i])
      if (p > best) best = p, next[i] = v;  // ties: the lower value
  }
  return true;
}

Score score(const tx::ModelRef& model, const tx::EnvSpec& spec, const std::vector<tx::Experience>& test,
            uint64_t seed) {
  Score sc;
  std::vector<double> next, buf;
  tx::Rng rng(seed);
  size_t unknown = 0;
  for (const tx::Experience& x : test) {
    double reward = 0;
    if (!predict(model, spec, x, next, reward, buf, rng)) {
      // Unknown: scored as predicting no change and reward 0 [CHOICE].
      next = x.state;
      reward = 0;
      ++unknown;
    }
    double d2 = 0;
    for (size_t i = 0; i < next.size(); ++i) d2 += (next[i] - x.next_state[i]) * (next[i] - x.next_state[i]);
    sc.state_error += std::sqrt(d2);
    sc.reward_error += std::fabs(reward - x.reward);
  }
  const double m = static_cast<double>(test.size());
  sc.state_error /= m;
  sc.reward_error /= m;
  sc.unknown_share = static_cast<double>(unknown) / m;
  return sc;
}

std::string fmt(double v) {
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

}  // namespace

ModelStudyOutcome run_model_study(const std::string& file, const ModelStudyOptions& options) {
  const SweepPlan plan = load_sweep(file);
  const ModelStudyConfig& study = plan.runs.front().config.model_study;
  if (!study.present)
    throw tx::ParameterError(file + ": document: no model_study block (texplore model-study needs data_sets, "
                             "train_sizes, test_size; see docs/experiments.md)");
  ModelStudyOutcome outcome;
  outcome.folder = options.output.empty() ? plan.output : options.output;
  const uint32_t sets = study.data_sets;
  const uint32_t max_train = study.train_sizes.back();

  Runtime::Options ro;
  ro.extra_paths = options.plugin_paths;
  // Every run composes once here, so a bad parameter is reported before
  // anything runs, and every run uses the env of the first.
  {
    Runtime rt(ro);
    for (const auto& run : plan.runs) {
      load_config_plugins(rt, run.config);
      compose(rt, run.config, tx::derive_seed(study.seed, 0));
    }
  }
  std::ostream& out = *options.out;
  out << "texplore model-study: " << plan.runs.size() << " model" << (plan.runs.size() == 1 ? "" : "s") << " x "
      << sets << " data sets (" << max_train << " training, " << study.test_size << " test experiences each) -> "
      << outcome.folder << "\n";

  // The data sets, drawn once from the first run's env.
  std::vector<DataSet> data(sets);
  {
    Runtime rt(ro);
    const Config& c0 = plan.runs.front().config;
    load_config_plugins(rt, c0);
    for (uint32_t d = 0; d < sets; ++d) {
      Agent a = compose(rt, c0, tx::derive_seed(study.seed, d));
      const uint64_t stream = tx::derive_seed(study.seed, 1000 + d);
      data[d].train = random_policy_data(a.env, c0.history, max_train, study.episode_steps, tx::derive_seed(stream, 1));
      data[d].test = random_policy_data(a.env, c0.history, study.test_size, study.episode_steps,
                                        tx::derive_seed(stream, 2));
    }
  }

  // scores[run][set][size]
  const size_t R = plan.runs.size(), S = study.train_sizes.size();
  std::vector<std::vector<std::vector<Score>>> scores(R, std::vector<std::vector<Score>>(sets, std::vector<Score>(S)));
  std::atomic<size_t> next_task{0};
  std::mutex error_mutex;
  std::string error;
  auto worker = [&]() {
    for (;;) {
      const size_t task = next_task.fetch_add(1);
      if (task >= R * sets) return;
      const size_t r = task / sets;
      const uint32_t d = static_cast<uint32_t>(task % sets);
      try {
        const Config& cfg = plan.runs[r].config;
        Runtime rt(ro);
        load_config_plugins(rt, cfg);
        Agent agent = compose(rt, cfg, tx::derive_seed(study.seed, d));
        tx::ModelRef model(agent.model);
        size_t done = 0;
        for (size_t k = 0; k < S; ++k) {
          const size_t n = study.train_sizes[k];
          model.update(std::vector<tx::Experience>(data[d].train.begin() + done, data[d].train.begin() + n));
          done = n;
          scores[r][d][k] = score(model, agent.spec, data[d].test, tx::derive_seed(study.seed, 7000 + d));
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error.empty()) error = "run " + plan.runs[r].name + ", data set " + std::to_string(d) + ": " + e.what();
        next_task.store(R * sets);
      }
    }
  };
  unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<size_t>(jobs, R * sets));
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (!error.empty()) throw tx::Error(TX_ERR_INTERNAL, file + ": " + error);

  fs::create_directories(outcome.folder);
  auto open = [&](const std::string& name) {
    const std::string path = (fs::path(outcome.folder) / name).string();
    std::ofstream f(path);
    if (!f) throw tx::Error(TX_ERR_STATE, "cannot write " + path + ": " + std::strerror(errno));
    outcome.files.push_back(path);
    return f;
  };
  {
    std::ofstream f = open("model_study.csv");
    f << "run,data_set,train_size,state_error,reward_error,unknown_share\n";
    for (size_t r = 0; r < R; ++r)
      for (uint32_t d = 0; d < sets; ++d)
        for (size_t k = 0; k < S; ++k) {
          const Score& s = scores[r][d][k];
          f << plan.runs[r].name << "," << d << "," << study.train_sizes[k] << "," << fmt(s.state_error) << ","
            << fmt(s.reward_error) << "," << fmt(s.unknown_share) << "\n";
        }
    if (!f) throw tx::Error(TX_ERR_STATE, "cannot write " + outcome.files.back());
  }
  std::ofstream summary = open("summary.csv");
  summary << "run,train_size,state_error_mean,state_error_ci95,reward_error_mean,reward_error_ci95,unknown_share\n";
  out << std::left << std::setw(28) << "model" << std::setw(8) << "n" << std::setw(22) << "state error"
      << std::setw(22) << "reward error" << "unknown\n";
  for (size_t r = 0; r < R; ++r) {
    std::ofstream dat = open("model_study_" + safe_name(plan.runs[r].name) + ".dat");
    for (size_t k = 0; k < S; ++k) {
      std::vector<double> se, re, un;
      for (uint32_t d = 0; d < sets; ++d) {
        se.push_back(scores[r][d][k].state_error);
        re.push_back(scores[r][d][k].reward_error);
        un.push_back(scores[r][d][k].unknown_share);
      }
      const MeanCI a = mean_ci(se), b = mean_ci(re), c = mean_ci(un);
      summary << plan.runs[r].name << "," << study.train_sizes[k] << "," << fmt(a.mean) << "," << fmt(a.half_width)
              << "," << fmt(b.mean) << "," << fmt(b.half_width) << "," << fmt(c.mean) << "\n";
      dat << study.train_sizes[k] << " " << fmt(a.mean) << " " << fmt(a.half_width) << " " << fmt(b.mean) << " "
          << fmt(b.half_width) << "\n";
      std::ostringstream st, rw;
      st << std::setprecision(4) << a.mean << " +- " << a.half_width;
      rw << std::setprecision(4) << b.mean << " +- " << b.half_width;
      out << std::left << std::setw(28) << plan.runs[r].name << std::setw(8) << study.train_sizes[k] << std::setw(22)
          << st.str() << std::setw(22) << rw.str() << std::setprecision(3) << c.mean << "\n";
    }
  }
  summary.close();

  if (!options.gnuplot.empty()) {
    std::ofstream gp = open("model_study.gp");
    for (const char* term : {"pngcairo size 900,600", "svg size 900,600"}) {
      const std::string ext = std::string(term).rfind("png", 0) == 0 ? "png" : "svg";
      for (int which = 0; which < 2; ++which) {
        const std::string what = which == 0 ? "state" : "reward";
        gp << "set terminal " << term << "\nset output 'model_study_" << what << "." << ext << "'\n"
           << "set termoption noenhanced\nset logscale xy\nset key outside right\n"
           << "set xrange [" << study.train_sizes.front() * 0.8 << ":" << study.train_sizes.back() * 1.25 << "]\n"
           << "set xlabel 'training experiences'\n"
           << "set ylabel 'mean " << (which == 0 ? "next-state error (Euclidean)" : "|expected - observed reward|")
           << ", 95% CI over " << sets << " data sets'\nset title '" << plan.name << ": " << what << " error'\nplot ";
        for (size_t r = 0; r < R; ++r)
          gp << (r ? ", " : "") << "'model_study_" << safe_name(plan.runs[r].name) << ".dat' using 1:"
             << (which == 0 ? "2:3" : "4:5") << " with yerrorlines title '" << plan.runs[r].name << "'";
        gp << "\n";
      }
    }
    gp.close();
    try {
      run_gnuplot(options.gnuplot, outcome.folder, "model_study.gp");
      for (const char* f : {"model_study_state.png", "model_study_state.svg", "model_study_reward.png",
                            "model_study_reward.svg"})
        outcome.files.push_back((fs::path(outcome.folder) / f).string());
    } catch (const tx::Error& e) {
      out << "texplore model-study: no plots: " << e.what() << "\n";
    }
  }
  out << "results: " << (fs::path(outcome.folder) / "summary.csv").string() << ", "
      << (fs::path(outcome.folder) / "model_study.csv").string() << "\n";
  return outcome;
}

}  // namespace texplore
