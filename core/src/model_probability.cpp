#include "model_probability.hpp"

#include <algorithm>

namespace texplore::detail {

bool next_state_probability(const tx::ModelRef& model, const double* state, const uint32_t* history,
                            uint32_t history_length, uint32_t action, const double* next, uint32_t num_features,
                            std::vector<double>& buf, double& p) {
  if (model.probability())
    return model.next_state_probability(state, history, history_length, action, next, p);
  uint32_t count = 0;
  if (!model.distribution(state, history, history_length, action, num_features, buf, count) || count == 0)
    return false;
  const size_t width = num_features + 3;
  p = 0;
  for (uint32_t j = 0; j < count; ++j)
    if (same_state(&buf[j * width + 3], next, num_features)) p += buf[j * width];
  return true;
}

double prediction_error(const tx::ModelRef& model, const tx::Experience& e, std::vector<double>& buf) {
  double p = 0;
  const uint32_t n = static_cast<uint32_t>(e.state.size());
  if (!next_state_probability(model, e.state.data(), e.history.data(), static_cast<uint32_t>(e.history.size()),
                              e.action, e.next_state.data(), n, buf, p))
    return 1.0;
  return std::clamp(1.0 - p, 0.0, 1.0);
}

}  // namespace texplore::detail
