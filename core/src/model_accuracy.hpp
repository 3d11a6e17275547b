// Internal: experiment.model_accuracy, the book's Fig. 6.8 measure. A fixed
// set of state-actions is drawn from the env's true model at the start of a
// trial (the same set for every run of a sweep, for a trial index), and the
// learned model is scored on them: the mean over the set of the variational
// distance between its next-state distribution and the true one,
//   d(s, a) = 1/2 sum_s' |P(s' | s, a) - Q(s' | s, a)| = 1 - sum_s' min(P, Q),
// where the sum runs over the true outcomes only (the model's mass elsewhere
// is what the minimum leaves out). A state-action the model cannot predict
// yet counts 1.
#pragma once

#include <cstdint>
#include <vector>

#include "texplore/core/config.hpp"
#include "texplore/sdk/handles.hpp"

namespace texplore::detail {

class ModelAccuracy {
 public:
  // Off (measure nothing) when config.experiment.model_accuracy is not set.
  // compose() has already refused an env without a true model and a model
  // with neither next-state probabilities nor a distribution (and config
  // parsing real-time RTMBA), so this only draws the state-actions.
  ModelAccuracy(const Config& config, uint32_t trial, const tx::EnvRef& env, const tx::ModelRef& model,
                uint32_t num_features);
  bool on() const { return every_ > 0; }
  // True after every `every` steps of the trial.
  bool due(uint64_t trial_steps) const { return every_ > 0 && trial_steps % every_ == 0; }
  double measure(const tx::ModelRef& model) const;

 private:
  struct Sample {
    std::vector<double> state;
    uint32_t action = 0;
    std::vector<std::vector<double>> next;  // distinct true next states
    std::vector<double> p;                  // their probabilities
  };
  double distance(const tx::ModelRef& model, const Sample& s, std::vector<double>& buf) const;
  uint64_t every_ = 0;
  uint32_t n_ = 0;
  bool use_probability_ = false;
  std::vector<Sample> samples_;
};

}  // namespace texplore::detail
