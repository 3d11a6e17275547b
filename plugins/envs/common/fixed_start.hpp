// The optional `start` parameter of the env plugins: a fixed start state
// instead of the env's own start distribution, [] (the default) for the
// latter. The convention (list type, "[]" default, exact length check) is
// the same in every env; descriptions, length messages and range checks stay
// each env's own. Header-only, SDK headers only; not a plugin.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "texplore/sdk.hpp"

namespace txenv {

// Schema entries: `start` as a list of reals (continuous states) or of
// integers (grid cells), default [].
inline tx::ParamDef real_start_param(const char* description) {
  return tx::param::real_list("start", "[]", description);
}
inline tx::ParamDef int_start_param(const char* description) {
  return tx::param::int_list("start", "[]", description);
}

// The given start: empty for [] (use the env's own start), else exactly
// `size` values; any other length fails with `expected` (the env's wording).
inline std::vector<double> read_real_start(const tx::Params& p, size_t size, const std::string& expected) {
  std::vector<double> v = p.get_real_list("start");
  if (!v.empty() && v.size() != size) p.fail("start", expected);
  return v;
}
inline std::vector<long long> read_int_start(const tx::Params& p, size_t size, const std::string& expected) {
  std::vector<long long> v = p.get_int_list("start");
  if (!v.empty() && v.size() != size) p.fail("start", expected);
  return v;
}

}  // namespace txenv
