// Internal: running gnuplot for `texplore plot` and `texplore model-study`.
#pragma once

#include <string>

namespace texplore {

// Runs gnuplot on `script` in `dir`; its output goes to gnuplot.log there.
// Throws tx::Error when gnuplot cannot be started or fails.
void run_gnuplot(const std::string& gnuplot, const std::string& dir, const std::string& script);

}  // namespace texplore
