// `texplore plot`: the figures of an experiment folder, drawn by gnuplot.
#pragma once

#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

namespace texplore {

struct PlotOptions {
  uint32_t window = 0;  // 0 = the run's plot.window
  bool svg = true, png = true;
  std::string gnuplot = "gnuplot";
  std::ostream* out = &std::cout;
};

struct PlotOutcome {
  std::vector<std::string> files;  // images, data, scripts and report.html
  std::string report;              // <dir>/report.html
};

// Draws learning curves (mean with 95% CI band over a sliding window),
// cumulative-reward curves and, for runs that recorded visits, state-visit
// heat maps, as PNG and SVG through gnuplot, plus an HTML report. Throws
// tx::Error when the folder holds no results or gnuplot fails.
PlotOutcome plot_experiment(const std::string& dir, const PlotOptions& options);

}  // namespace texplore
