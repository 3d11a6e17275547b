// Internal: the probability a learned model gives to one next state, by its
// TX_MODEL_EXT_PROBABILITY when offered, else by summing its full
// distribution's outcomes equal to it (abi.h: features equal within 1e-9).
// Shared by experiment.model_accuracy and the prediction error explorers
// are told (TX_EXPLORER_EXT_PREDICTION_ERROR).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "texplore/sdk/handles.hpp"

namespace texplore::detail {

constexpr double kSameFeatureValue = 1e-9;

inline bool same_state(const double* a, const double* b, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i)
    if (std::fabs(a[i] - b[i]) > kSameFeatureValue) return false;
  return true;
}

// True when the model offers either way of answering.
inline bool answers_next_state_probability(const tx::ModelRef& model) {
  return model.probability() != nullptr || model.has_distribution();
}

// P(next | s, h, a) in `p`; false when the model has no prediction for
// (s, h, a). `buf` is scratch space for the distribution.
bool next_state_probability(const tx::ModelRef& model, const double* state, const uint32_t* history,
                            uint32_t history_length, uint32_t action, const double* next, uint32_t num_features,
                            std::vector<double>& buf, double& p);

// The model's error on a real experience, 1 - P(s' | s, h, a) clamped to
// [0, 1]; 1 when it has no prediction.
double prediction_error(const tx::ModelRef& model, const tx::Experience& e, std::vector<double>& buf);

}  // namespace texplore::detail
