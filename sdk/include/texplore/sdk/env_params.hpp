// Parameters most environments share, so their name, type, width and range
// are one convention: `max_steps` (the EpisodeClock cap) and `start` (a fixed
// start state instead of the env's own start distribution). Defaults and
// descriptions stay each env's own: they are user docs (`texplore describe`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "texplore/sdk/params.hpp"

namespace tx {

// `max_steps`: episode cap in steps, 0 (= none) to 1e8.
inline ParamDef max_steps_param(const char* default_steps, const char* description) {
  return param::uint32("max_steps", default_steps, description).range(0, 100000000);
}
inline uint32_t read_max_steps(const Params& p) { return p.get<uint32_t>("max_steps"); }

// `start`: a list of reals (continuous states) or integers (grid cells),
// default [] = the env's own start distribution.
inline ParamDef real_start_param(const char* description) {
  return param::real_list("start", "[]", description);
}
inline ParamDef int_start_param(const char* description) {
  return param::int_list("start", "[]", description);
}
// The given start: empty for [], else exactly `size` values; any other
// length fails with `expected` (the env's wording).
inline std::vector<double> read_real_start(const Params& p, size_t size, const std::string& expected) {
  std::vector<double> v = p.get_real_list("start");
  if (!v.empty() && v.size() != size) p.fail("start", expected);
  return v;
}
inline std::vector<long long> read_int_start(const Params& p, size_t size, const std::string& expected) {
  std::vector<long long> v = p.get_int_list("start");
  if (!v.empty() && v.size() != size) p.fail("start", expected);
  return v;
}

}  // namespace tx
