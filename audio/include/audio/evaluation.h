// Held-out evaluation as in §4: train on some repetitions, predict the rest,
// score ε and ρ per parameter pooled over every held-out frame (metrics.h).
//
// Folds by repetition: each distinct repetition number is held out once while
// the others train (the paper's one-of-five split, generalised and rotated so
// every take is tested once).
#pragma once

#include <stop_token>
#include <string>
#include <vector>

#include "audio/corpus.h"
#include "audio/metrics.h"
#include "audio/model.h"

namespace speechface::audio {

struct TakePrediction {
  std::string id;
  int repetition = 0;
  std::vector<double> t_s;
  Matrix predicted;  // smoothed, as scored
  Matrix truth;
};

struct Evaluation {
  ModelSettings settings;
  std::vector<std::string> param_names;
  std::vector<ParameterScore> params;
  double mean_eps = 0.0;
  double mean_rho = 0.0;
  size_t frames = 0;
  size_t folds = 0;
  size_t training_rows = 0;  // table size of the last fold
  std::vector<TakePrediction> takes;
};

// Throws when fewer than two distinct repetitions exist; throws
// capture::Stopped, between folds, once `stop` is asked.
Evaluation cross_validate_by_repetition(const std::vector<TakeData>& takes,
                                        const ModelSettings& settings, std::stop_token stop = {});

}  // namespace speechface::audio
