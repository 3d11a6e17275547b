// `texplore model-study FILE.yaml`: the accuracy of models trained on
// growing prefixes of fixed data sets (the book's model comparison, Section
// 5.2.1, Figs. 5.7-5.8). The file is an experiment file whose runs (one, or
// a sweep's) are the models compared, with a `model_study:` block:
//
//   model_study:
//     data_sets: 10              # independent data sets; the CIs are over them
//     train_sizes: [50, 200, 1000]
//     test_size: 10000           # held-out experiences per data set
//     episode_steps: 1000        # longest episode of the uniform random policy
//     seed: 57
//
// Data set d is drawn with the uniform random policy from the env, its
// training episodes and test episodes from two separate seed streams of
// (seed, d), so every model sees the same data. Each model is trained on the
// first n training experiences for every n, in order, and scored on the
// test set: the Euclidean distance between its predicted next state and the
// observed one, and |expected reward - observed reward|.
#pragma once

#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

namespace texplore {

struct ModelStudyOptions {
  std::string output;                      // "" = the file's experiment.output
  std::vector<std::string> plugin_paths;
  unsigned jobs = 0;                       // concurrent (model, data set) pairs; 0 = the cores
  std::string gnuplot = "gnuplot";         // "" = no plots
  std::ostream* out = &std::cout;
};

struct ModelStudyOutcome {
  std::string folder;
  std::vector<std::string> files;
};

// Throws tx::Error "FILE:LINE:COL: path: cause" for a bad file (one without
// a model_study block included), and for a plugin that fails.
ModelStudyOutcome run_model_study(const std::string& file, const ModelStudyOptions& options);

}  // namespace texplore
