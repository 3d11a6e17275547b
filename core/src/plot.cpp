// `texplore plot`: learning curves with 95% confidence bands over a sliding
// window (as the book's figures), cumulative-reward curves and state-visit
// heat maps (as its Fuel World figures 5.5/5.6), model-accuracy curves (as its
// Fig. 6.8, from experiment.model_accuracy), drawn by gnuplot into PNG
// and SVG, and an HTML report that sets them beside each run's config.
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "texplore/core/plot.hpp"
#include "texplore/core/results.hpp"
#include "result_folder.hpp"
#include "texplore/sdk/error.hpp"

namespace fs = std::filesystem;

#include "gnuplot.hpp"

namespace texplore {
namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Curve {
  std::vector<double> mean, lo, hi, cmean, clo, chi;
  // Mean over the same trials of the wall time elapsed from the trial's start
  // to the end of each episode: the x of reward against time (book Fig. 5.19).
  std::vector<double> elapsed;
  std::vector<size_t> n;
};

// A failed trial's episodes stop part way: averaged in, they would bias the
// curves from the episode it stopped at on (as in summary.json).
bool averaged(const TrialRecord& t) { return !t.result.failed && !t.result.interrupted; }

Curve curves(const ResultRun& run, uint32_t window) {
  Curve c;
  size_t episodes = 0;
  for (const auto& t : run.trials)
    if (averaged(t)) episodes = std::max(episodes, t.result.episodes.size());
  const size_t w = std::max<uint32_t>(1, window);
  std::vector<double> wsum(run.trials.size(), 0), csum(run.trials.size(), 0), tsum(run.trials.size(), 0);
  for (size_t e = 0; e < episodes; ++e) {
    std::vector<double> v, cv, tv;
    for (size_t i = 0; i < run.trials.size(); ++i) {
      if (!averaged(run.trials[i])) continue;
      const auto& eps = run.trials[i].result.episodes;
      if (e >= eps.size()) continue;
      wsum[i] += eps[e].episode_return;
      if (e >= w) wsum[i] -= eps[e - w].episode_return;
      csum[i] += eps[e].episode_return;
      tsum[i] += eps[e].wall_time_s;
      tv.push_back(tsum[i]);
      v.push_back(wsum[i] / static_cast<double>(std::min(w, e + 1)));
      cv.push_back(csum[i]);
    }
    const MeanCI m = mean_ci(v), cm = mean_ci(cv);
    c.mean.push_back(m.mean);
    c.lo.push_back(m.mean - m.half_width);
    c.hi.push_back(m.mean + m.half_width);
    c.cmean.push_back(cm.mean);
    c.clo.push_back(cm.mean - cm.half_width);
    c.chi.push_back(cm.mean + cm.half_width);
    c.elapsed.push_back(mean_ci(tv).mean);
    c.n.push_back(m.n);
  }
  return c;
}

std::string gp_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

struct Heatmap {
  std::string title, base;  // base file name without extension
  size_t run = 0;
  long x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  std::string xname, yname;
};

int index_of(const std::vector<tx::Feature>& f, const std::string& name) {
  for (size_t i = 0; i < f.size(); ++i)
    if (lower(f[i].name) == lower(name)) return static_cast<int>(i);
  return -1;
}

// Picks the heat map axes: the configured names, else col/x across and
// row/y down, else the first two integer features.
bool heat_axes(const ResultRun& run, int& xi, int& yi) {
  const auto& f = run.features;
  xi = yi = -1;
  if (run.have_config && !run.config.plot.heatmap_x.empty()) xi = index_of(f, run.config.plot.heatmap_x);
  if (run.have_config && !run.config.plot.heatmap_y.empty()) yi = index_of(f, run.config.plot.heatmap_y);
  for (const char* n : {"col", "column", "x"})
    if (xi < 0) xi = index_of(f, n);
  for (const char* n : {"row", "y"})
    if (yi < 0) yi = index_of(f, n);
  for (size_t i = 0; i < f.size() && (xi < 0 || yi < 0); ++i) {
    if (!f[i].is_integer || static_cast<int>(i) == xi || static_cast<int>(i) == yi) continue;
    if (xi < 0) xi = static_cast<int>(i);
    else yi = static_cast<int>(i);
  }
  return xi >= 0 && yi >= 0 && xi != yi;
}


}  // namespace

PlotOutcome plot_experiment(const std::string& dir_in, const PlotOptions& o) {
  std::string dir = dir_in;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw tx::Error(TX_ERR_NOT_FOUND, dir + ": no such folder");
  std::vector<ResultRun> runs = load_result_runs(dir);
  size_t with_data = 0;
  for (const auto& r : runs) with_data += r.trials.empty() ? 0 : 1;
  if (with_data == 0)
    throw tx::Error(TX_ERR_NOT_FOUND, dir + ": no results to plot (no trials saved yet; run 'texplore run' or "
                                            "'texplore sweep' first)");

  const std::string pdir = dir + "/plots";
  fs::create_directories(pdir + "/data", ec);
  if (ec) throw tx::Error(TX_ERR_STATE, pdir + ": cannot create folder: " + ec.message());
  PlotOutcome out;

  const ResultRun* first = nullptr;
  for (const auto& r : runs)
    if (r.have_config && !first) first = &r;
  const uint32_t window = o.window ? o.window : first ? first->config.plot.window : 1;
  std::string title = first && !first->config.plot.title.empty() ? first->config.plot.title : "";
  std::string exp_name;
  {
    YAML::Node j;
    try {
      if (fs::exists(dir + "/index.json", ec)) j = YAML::LoadFile(dir + "/index.json");
      exp_name = j["name"].as<std::string>("");
    } catch (const std::exception&) {
    }
    if (exp_name.empty()) exp_name = runs.size() == 1 ? runs[0].name : fs::path(dir).filename().string();
  }
  if (title.empty()) title = exp_name;
  const double threshold = first ? first->config.experiment.threshold : NAN;

  // ---- data files ----------------------------------------------------------
  std::vector<size_t> plotted;
  bool against_time = false;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].trials.empty()) continue;
    const Curve c = curves(runs[i], window);
    char name[64];
    std::snprintf(name, sizeof(name), "data/run-%02zu.dat", i);
    std::ostringstream os;
    size_t left_out = 0;
    for (const auto& t : runs[i].trials) left_out += averaged(t) ? 0 : 1;
    os << "# run " << runs[i].name << ": " << runs[i].trials.size() << " trials"
       << (left_out ? " (" + std::to_string(left_out) + " failed, left out)" : "") << ", " << window
       << "-episode sliding window\n# episode mean ci_low ci_high cumulative_mean cumulative_low cumulative_high n "
          "elapsed_s\n";
    char buf[320];
    for (size_t e = 0; e < c.mean.size(); ++e) {
      std::snprintf(buf, sizeof(buf), "%zu %.10g %.10g %.10g %.10g %.10g %.10g %zu %.10g\n", e + 1, c.mean[e],
                    c.lo[e], c.hi[e], c.cmean[e], c.clo[e], c.chi[e], c.n[e], c.elapsed[e]);
      os << buf;
    }
    write_file_atomic(pdir + "/" + name, os.str());
    out.files.push_back(pdir + "/" + name);
    plotted.push_back(i);
    // Reward against wall time says something only when time was real; a
    // deterministic run's clock measures this machine's speed, not the agent.
    const bool timed = runs[i].have_config && !runs[i].config.architecture.deterministic;
    if (timed && !c.elapsed.empty() && c.elapsed.front() > 0) against_time = true;
  }

  // ---- model accuracy (experiment.model_accuracy, the book's Fig. 6.8) ------
  std::vector<size_t> with_accuracy;
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto by_step = accuracy_by_step(runs[i]);
    if (by_step.empty()) continue;
    char name[64];
    std::snprintf(name, sizeof(name), "data/accuracy-%02zu.dat", i);
    std::ostringstream os;
    os << "# run " << runs[i].name << ": the model's mean variational distance from the env's true next-state "
          "distributions, over the trials\n# step mean ci_low ci_high n\n";
    char buf[256];
    for (const auto& [step, d] : by_step) {
      const MeanCI m = mean_ci(d);
      std::snprintf(buf, sizeof(buf), "%llu %.10g %.10g %.10g %zu\n", static_cast<unsigned long long>(step), m.mean,
                    m.mean - m.half_width, m.mean + m.half_width, m.n);
      os << buf;
    }
    write_file_atomic(pdir + "/" + name, os.str());
    out.files.push_back(pdir + "/" + name);
    with_accuracy.push_back(i);
  }

  // ---- strategy weights (an explorer such as LEO; the book's Fig. 6.13) ------
  struct WeightsPlot {
    size_t run = 0;
    std::vector<std::string> names;
    std::string data, base;  // data file, image name without extension
  };
  std::vector<WeightsPlot> weights_plots;
  for (size_t i = 0; i < runs.size(); ++i) {
    // The trials averaged: those with the first such trial's strategies.
    std::vector<std::string> names;
    std::vector<const TrialResult*> with_names;
    size_t episodes = 0;
    for (const auto& t : runs[i].trials) {
      if (!averaged(t) || t.result.strategy_names.empty()) continue;
      if (names.empty()) names = t.result.strategy_names;
      if (t.result.strategy_names != names) continue;
      with_names.push_back(&t.result);
      episodes = std::max(episodes, t.result.episodes.size());
    }
    if (names.empty()) continue;
    std::ostringstream os;
    os << "# run " << runs[i].name << ": each strategy's weight after the episode, mean over the trials\n# episode";
    for (const auto& n : names) os << ' ' << gp_string(n);
    os << '\n';
    char buf[64];
    for (size_t e = 0; e < episodes; ++e) {
      os << e + 1;
      for (size_t k = 0; k < names.size(); ++k) {
        std::vector<double> w;
        for (const TrialResult* t : with_names)
          if (e < t->episodes.size() && k < t->episodes[e].strategy_weights.size())
            w.push_back(t->episodes[e].strategy_weights[k]);
        std::snprintf(buf, sizeof(buf), " %.10g", w.empty() ? NAN : mean_ci(w).mean);
        os << buf;
      }
      os << '\n';
    }
    char name[64], base[64];
    std::snprintf(name, sizeof(name), "data/strategies-%02zu.dat", i);
    std::snprintf(base, sizeof(base), "strategy_weights-%02zu", i);
    write_file_atomic(pdir + "/" + name, os.str());
    out.files.push_back(pdir + "/" + name);
    weights_plots.push_back({i, names, name, base});
  }

  // ---- heat maps -------------------------------------------------------------
  std::vector<Heatmap> heatmaps;
  for (size_t i = 0; i < runs.size(); ++i) {
    const ResultRun& run = runs[i];
    bool has_visits = false;
    for (const auto& t : run.trials) has_visits = has_visits || !t.visits.empty();
    int xi = -1, yi = -1;
    if (!has_visits || !heat_axes(run, xi, yi)) continue;
    const auto& fx = run.features[static_cast<size_t>(xi)];
    const auto& fy = run.features[static_cast<size_t>(yi)];
    const long x0 = std::lround(fx.min), x1 = std::lround(fx.max), y0 = std::lround(fy.min), y1 = std::lround(fy.max);
    if (x1 < x0 || y1 < y0 || (x1 - x0 + 1) * (y1 - y0 + 1) > 4000000) continue;
    const uint32_t n = run.have_config ? run.config.plot.heatmap_episodes : 50;
    for (int phase = 0; phase < 2; ++phase) {
      std::vector<double> grid(static_cast<size_t>((x1 - x0 + 1) * (y1 - y0 + 1)), 0.0);
      size_t trials = 0;
      for (const auto& t : run.trials) {
        if (t.visits.empty()) continue;
        ++trials;
        const size_t total = t.visits.size();
        const size_t from = phase == 0 ? 0 : (total > n ? total - n : 0);
        const size_t to = phase == 0 ? std::min<size_t>(n, total) : total;
        for (size_t e = from; e < to; ++e)
          for (const auto& v : t.visits[e]) {
            if (static_cast<size_t>(std::max(xi, yi)) >= v.state.size()) continue;
            const long x = static_cast<long>(v.state[static_cast<size_t>(xi)]);
            const long y = static_cast<long>(v.state[static_cast<size_t>(yi)]);
            if (x < x0 || x > x1 || y < y0 || y > y1) continue;
            grid[static_cast<size_t>((y - y0) * (x1 - x0 + 1) + (x - x0))] += static_cast<double>(v.count);
          }
      }
      if (!trials) continue;
      std::ostringstream os;
      os << "# visits per trial to (" << fx.name << ", " << fy.name << "), summed over the other features, "
         << (phase == 0 ? "first " : "last ") << n << " episodes, " << trials << " trials\n";
      for (long x = x0; x <= x1; ++x) {
        for (long y = y0; y <= y1; ++y)
          os << x << ' ' << y << ' '
             << grid[static_cast<size_t>((y - y0) * (x1 - x0 + 1) + (x - x0))] / static_cast<double>(trials) << '\n';
        os << '\n';
      }
      char base[64];
      std::snprintf(base, sizeof(base), "heatmap-%02zu-%s", i, phase == 0 ? "first" : "last");
      write_file_atomic(pdir + "/data/" + base + ".dat", os.str());
      out.files.push_back(pdir + "/data/" + std::string(base) + ".dat");
      Heatmap h;
      h.base = base;
      h.run = i;
      h.x0 = x0, h.x1 = x1, h.y0 = y0, h.y1 = y1;
      h.xname = fx.name;
      h.yname = fy.name;
      h.title = run.name + ": visits per trial, " + (phase == 0 ? "first " : "last ") + std::to_string(n) +
                " episodes (" + fx.name + " x " + fy.name + ")";
      heatmaps.push_back(h);
    }
  }

  // ---- gnuplot script --------------------------------------------------------
  std::ostringstream gp;
  gp << "# Generated by 'texplore plot'; run 'gnuplot plots.gp' in this folder to redraw.\n"
     << "set datafile commentschars '#'\nset grid\nset key outside top center horizontal\n";
  struct Term {
    const char* ext;
    const char* term;
  };
  std::vector<Term> terms;
  if (o.png) terms.push_back({"png", "pngcairo size 1100,650 noenhanced font 'sans,11'"});
  if (o.svg) terms.push_back({"svg", "svg size 1100,650 dynamic noenhanced font 'sans,11'"});
  // time_axis: x is the mean wall time at each episode's end, on a log
  // axis (the book's Fig. 5.19, right).
  auto curve_plot = [&](bool cumulative, bool time_axis, const std::string& base, const std::string& ylabel) {
    for (const auto& t : terms) {
      gp << "\nset terminal " << t.term << "\nset output '" << base << "." << t.ext << "'\n"
         << "set title "
         << gp_string(title + (cumulative      ? ": cumulative reward"
                               : time_axis ? ": reward per episode against wall time"
                                              : ": reward per episode"))
         << "\n"
         << (time_axis ? "set logscale x\nset xlabel 'Wall time since the trial began (s, mean over trials)'\n"
                          : "set xlabel 'Episode'\n")
         << "set ylabel " << gp_string(ylabel) << "\n";
      if (!cumulative && std::isfinite(threshold))
        gp << "set arrow 1 from graph 0, first " << threshold << " to graph 1, first " << threshold
           << " nohead dashtype 2 lc rgb '#777777'\n";
      else
        gp << "unset arrow 1\n";
      gp << "plot ";
      for (size_t k = 0; k < plotted.size(); ++k) {
        const size_t i = plotted[k];
        char file[64];
        std::snprintf(file, sizeof(file), "data/run-%02zu.dat", i);
        const char* color = kColors[k % 8];
        const int dt = static_cast<int>(k / 8) + 1;
        const int c0 = cumulative ? 6 : 3;
        const int x = time_axis ? 9 : 1;
        gp << (k ? ", \\\n     " : "") << "'" << file << "' using " << x << ":" << c0 << ":" << c0 + 1
           << " with filledcurves fc rgb '" << color << "' fs transparent solid 0.18 noborder notitle, \\\n     '"
           << file << "' using " << x << ":" << (cumulative ? 5 : 2) << " with lines lw 2 dt " << dt << " lc rgb '" << color
           << "' title " << gp_string(runs[i].name + " (" + std::to_string(runs[i].trials.size()) + " trials)");
      }
      gp << "\n" << (time_axis ? "unset logscale x\n" : "");
    }
  };
  const std::string reward_label = window > 1 ? "Average reward (" + std::to_string(window) +
                                                    "-episode sliding window, 95% CI)"
                                              : "Reward per episode (mean, 95% CI)";
  curve_plot(false, false, "learning_curve", reward_label);
  curve_plot(true, false, "cumulative", "Cumulative reward (mean, 95% CI)");
  if (against_time) curve_plot(false, true, "reward_vs_time", reward_label);
  if (!with_accuracy.empty())
    for (const auto& t : terms) {
      gp << "\nset terminal " << t.term << "\nset output 'model_accuracy." << t.ext << "'\n"
         << "set title " << gp_string(title + ": model accuracy") << "\nset xlabel 'Step'\n"
         << "set ylabel 'Variational distance from the true model (mean, 95% CI)'\nunset arrow 1\nplot ";
      for (size_t k = 0; k < with_accuracy.size(); ++k) {
        const size_t i = with_accuracy[k];
        char file[64];
        std::snprintf(file, sizeof(file), "data/accuracy-%02zu.dat", i);
        const char* color = kColors[k % 8];
        gp << (k ? ", \\\n     " : "") << "'" << file << "' using 1:3:4 with filledcurves fc rgb '" << color
           << "' fs transparent solid 0.18 noborder notitle, \\\n     '" << file << "' using 1:2 with lines lw 2 dt "
           << static_cast<int>(k / 8) + 1 << " lc rgb '" << color << "' title " << gp_string(runs[i].name);
      }
      gp << "\n";
    }
  gp << "\nunset arrow 1\n";
  for (const auto& wp : weights_plots) {
    for (const auto& t : terms) {
      gp << "\nset terminal " << t.term << "\nset output '" << wp.base << "." << t.ext << "'\n"
         << "set title " << gp_string(runs[wp.run].name + ": strategy weights") << "\nset xlabel 'Episode'\n"
         << "set ylabel 'Weight after the episode (mean over trials)'\nplot ";
      for (size_t k = 0; k < wp.names.size(); ++k)
        gp << (k ? ", \\\n     " : "") << "'" << wp.data << "' using 1:" << k + 2 << " with lines lw 2 dt "
           << k / 8 + 1 << " lc rgb '" << kColors[k % 8] << "' title " << gp_string(wp.names[k]);
      gp << "\n";
    }
  }
  for (const auto& h : heatmaps) {
    // Grid rows count downwards, as the book draws its grid worlds.
    const bool rows_down = lower(h.yname) == "row";
    for (const auto& t : terms) {
      gp << "\nset terminal " << t.term << "\nset output '" << h.base << "." << t.ext << "'\n"
         << "set title " << gp_string(h.title) << "\nset xlabel " << gp_string(h.xname) << "\nset ylabel "
         << gp_string(h.yname) << "\nunset grid\nset key off\n"
         << "set palette defined (0 '#ffffff', 1 '#fde725', 2 '#21918c', 3 '#3b0f70')\nset size ratio -1\n"
         << "set xrange [" << h.x0 - 0.5 << ":" << h.x1 + 0.5 << "]\n";
      if (rows_down) gp << "set yrange [" << h.y1 + 0.5 << ":" << h.y0 - 0.5 << "]\n";
      else gp << "set yrange [" << h.y0 - 0.5 << ":" << h.y1 + 0.5 << "]\n";
      gp << "plot 'data/" << h.base << ".dat' using 1:2:3 with image\n"
         << "set size noratio\nset autoscale xy\nset grid\nset key outside top center horizontal\n";
    }
  }
  write_file_atomic(pdir + "/plots.gp", gp.str());
  out.files.push_back(pdir + "/plots.gp");
  run_gnuplot(o.gnuplot, pdir, "plots.gp");
  std::vector<std::string> images = {"learning_curve", "cumulative"};
  if (against_time) images.push_back("reward_vs_time");
  if (!with_accuracy.empty()) images.push_back("model_accuracy");
  for (const auto& wp : weights_plots) images.push_back(wp.base);
  for (const auto& h : heatmaps) images.push_back(h.base);
  for (const auto& b : images)
    for (const auto& t : terms) out.files.push_back(pdir + "/" + b + "." + t.ext);

  // ---- HTML report -----------------------------------------------------------
  const char* ext = o.svg ? "svg" : "png";
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << html(title)
    << "</title>\n<style>body{font-family:sans-serif;margin:1.5em;max-width:1800px}"
       ".row{display:flex;flex-wrap:wrap;gap:1.5em;align-items:flex-start}.fig{flex:1 1 700px;min-width:500px}"
       ".fig img{width:100%;border:1px solid #ddd}.side{flex:1 1 420px;min-width:360px}"
       "pre{background:#f6f6f6;padding:.6em;overflow:auto;font-size:12px;max-height:28em}"
       "table{border-collapse:collapse;font-size:14px}td,th{border:1px solid #ccc;padding:.25em .6em;text-align:right}"
       "td:first-child,th:first-child{text-align:left}.book{background:#fff8e0;padding:.6em;border-left:4px solid #e0b000}"
       "</style></head><body>\n<h1>" << html(title) << "</h1>\n<p>Experiment folder <code>" << html(dir)
    << "</code>. Curves show the mean over trials with a 95% confidence band (Student t)"
    << (window > 1 ? ", each trial first averaged over a " + std::to_string(window) + "-episode sliding window" : "")
    << ".</p>\n";
  if (first && (!first->config.plot.book_figure.empty() || !first->config.plot.book_result.empty())) {
    h << "<div class=\"book\"><b>Book";
    if (!first->config.plot.book_figure.empty()) h << " figure " << html(first->config.plot.book_figure);
    h << ":</b> " << html(first->config.plot.book_result) << "</div>\n";
  }
  h << "<h2>Runs</h2>\n<table><tr><th>run</th><th>trials</th><th>failed</th><th>episodes</th>"
       "<th>first 10 mean</th><th>last 10 mean</th><th>cumulative return (95% CI)</th></tr>\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const ResultRun& r = runs[i];
    std::vector<TrialResult> results;
    size_t failed = 0, episodes = 0;
    for (const auto& t : r.trials) {
      if (averaged(t)) results.push_back(t.result);
      failed += t.result.failed ? 1 : 0;
      episodes = std::max(episodes, t.result.episodes.size());
    }
    std::vector<double> cum;
    for (const auto& t : results) {
      double s = 0;
      for (const auto& e : t.episodes) s += e.episode_return;
      if (!t.episodes.empty()) cum.push_back(s);
    }
    const FirstLast fl = first_last_10(results);
    const MeanCI &f10 = fl.first10, &l10 = fl.last10, c = mean_ci(cum);
    char buf[512];
    std::snprintf(buf, sizeof(buf),
                  "<tr><td>%s</td><td>%zu</td><td>%zu</td><td>%zu</td><td>%.4g</td><td>%.4g</td><td>%.5g &plusmn; "
                  "%.3g</td></tr>\n",
                  html(r.name).c_str(), r.trials.size(), failed, episodes, f10.mean, l10.mean, c.mean, c.half_width);
    h << buf;
  }
  h << "</table>\n";
  auto config_side = [&](size_t i) {
    const ResultRun& r = runs[i];
    std::ostringstream s;
    s << "<div class=\"side\"><h3>" << html(r.name) << "</h3>";
    if (!r.settings.empty()) {
      s << "<p>";
      for (const auto& kv : r.settings) s << "<code>" << html(kv.first) << " = " << html(kv.second) << "</code><br>";
      s << "</p>";
    }
    s << "<details" << (runs.size() == 1 ? " open" : "") << "><summary>config.resolved.yaml</summary><pre>"
      << html(r.resolved.empty() ? "(not found)" : r.resolved) << "</pre></details></div>\n";
    return s.str();
  };
  h << "<h2>Learning curves</h2>\n<div class=\"row\"><div class=\"fig\"><img src=\"plots/learning_curve." << ext
    << "\" alt=\"learning curves\"></div><div class=\"fig\"><img src=\"plots/cumulative." << ext
    << "\" alt=\"cumulative reward\"></div></div>\n";
  if (against_time)
    h << "<h2>Reward against wall time</h2>\n<p>Each episode's mean reward at the mean wall time its trials had "
         "taken by its end (log axis).</p>\n<div class=\"row\"><div class=\"fig\"><img src=\"plots/reward_vs_time."
      << ext << "\" alt=\"reward against wall time\"></div></div>\n";
  if (!with_accuracy.empty())
    h << "<h2>Model accuracy</h2>\n<div class=\"row\"><div class=\"fig\"><img src=\"plots/model_accuracy." << ext
      << "\" alt=\"model accuracy\"></div></div>\n";
  if (!weights_plots.empty()) {
    h << "<h2>Strategy weights</h2>\n<p>The weight each strategy had after each episode (book Eq. 24), mean over "
         "the trials.</p>\n<div class=\"row\">";
    for (const auto& wp : weights_plots)
      h << "<div class=\"fig\"><img src=\"plots/" << wp.base << "." << ext << "\" alt=\"" << html(wp.base)
        << "\"></div>";
    h << "</div>\n";
  }
  if (!heatmaps.empty()) {
    h << "<h2>State visits</h2>\n<div class=\"row\">";
    for (const auto& hm : heatmaps)
      h << "<div class=\"fig\" style=\"flex-basis:500px\"><img src=\"plots/" << hm.base << "." << ext << "\" alt=\""
        << html(hm.title) << "\"></div>";
    h << "</div>\n";
  }
  h << "<h2>Configurations</h2>\n<div class=\"row\">";
  for (size_t i = 0; i < runs.size(); ++i) h << config_side(i);
  h << "</div>\n<p>Data: <code>plots/data/*.dat</code>, script: <code>plots/plots.gp</code>, per-episode CSV and "
       "summary.json in each run's folder.</p>\n</body></html>\n";
  out.report = dir + "/report.html";
  write_file_atomic(out.report, h.str());
  out.files.push_back(out.report);
  return out;
}

// Runs gnuplot (gnuplot.hpp) on `script` in `dir`; its output goes to gnuplot.log there.
void run_gnuplot(const std::string& gnuplot, const std::string& dir, const std::string& script) {
  const std::string log = dir + "/gnuplot.log";
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw tx::Error(TX_ERR_STATE, std::string("cannot start gnuplot: ") + std::strerror(errno));
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    FILE* f = std::freopen("gnuplot.log", "w", stdout);
    if (f) dup2(fileno(stdout), fileno(stderr));
    execlp(gnuplot.c_str(), gnuplot.c_str(), script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw tx::Error(TX_ERR_NOT_FOUND, "gnuplot not found ('" + gnuplot +
                                          "'): install it (apt-get install gnuplot-nox, as tools/install-deps.sh "
                                          "does); the data and scripts are in " + dir);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    // The program, how it ended and the last thing it said: a reason even
    // when it printed nothing (e.g. --gnuplot /bin/false).
    std::string last;
    std::ifstream in(log);
    for (std::string l; std::getline(in, l);)
      if (l.find_first_not_of(" \t^") != std::string::npos) last = l;
    const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                            : WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                                                        strsignal(WTERMSIG(status)) + ")"
                                                  : "ended abnormally";
    throw tx::Error(TX_ERR_STATE, "gnuplot failed on " + dir + "/" + script + ": '" + gnuplot + "' " + how +
                                      (last.empty() ? " and printed nothing" : ": " + last) + " (see " + log + ")");
  }
}

}  // namespace texplore
