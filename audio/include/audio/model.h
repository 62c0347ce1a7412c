// The audio→visual lookup table of §3.3 and the nearest-neighbour predictor.
//
// Training pairs every frame's stacked acoustic vector a_n(k) (delay_line.h,
// z-scored with training statistics, normalizer.h) with its articulatory vector
// v(k). Prediction finds, for each new frame, the nearest table row (Euclidean)
// and returns its v; with k > 1 the k nearest are averaged (k = 1 is the
// paper). Whole-take predictions are then mean-filtered (smoothing.h).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "audio/delay_line.h"
#include "audio/features.h"
#include "audio/matrix.h"
#include "audio/neighbour_index.h"
#include "audio/normalizer.h"

namespace speechface::audio {

struct ModelSettings {
  FeatureOptions features;
  ContextOptions context;
  int k = 1;                // §3.3: the single nearest neighbour
  double smooth_ms = 50.0;  // §4: 50 ms mean filter on the predictions
  IndexOptions index;
  void check() const;
  // "pcbf context 5 step 5 k 1 smooth 50 ms index auto" for reports.
  std::string describe() const;
};

// Settings for a model that looks only back, for live use without look-ahead:
// the delay line's past taps, and the F0 window that ends with the block.
ModelSettings causal_settings(ModelSettings settings);

// One take's frames: base features and articulatory targets, the same rows.
struct TrainingTake {
  Matrix features;
  Matrix targets;
};

struct Model {
  ModelSettings settings;
  std::vector<std::string> feature_names;
  std::vector<std::string> param_names;
  Normalizer normalizer;
  Matrix inputs;   // table rows: stacked, normalised acoustic vectors
  Matrix outputs;  // table rows: articulatory parameters
};

// Builds the table from takes (each stacked within itself, so no context
// crosses a take boundary). Throws on empty input or mismatched shapes.
Model train_model(std::span<const TrainingTake> takes, const ModelSettings& settings,
                  const std::vector<std::string>& feature_names,
                  const std::vector<std::string>& param_names);

class Predictor {
 public:
  // Takes the model and builds its search index. Thread-safe to query after.
  explicit Predictor(Model model);
  const Model& model() const { return model_; }
  IndexKind index_kind() const { return index_.kind(); }

  // Per-frame nearest-neighbour prediction of one take, unsmoothed.
  Matrix predict_raw(const Matrix& features) const;
  // predict_raw, then the mean filter of the settings: what `evaluate` scores.
  Matrix predict(const Matrix& features) const;
  // Live use: one stacked, already normalised vector (inputs.cols values) to
  // the parameters (param_names.size() values), unsmoothed.
  void predict_stacked(const float* stacked, float* out) const;

 private:
  Model model_;
  NeighbourIndex index_;
};

}  // namespace speechface::audio
