#include "audio/model.h"

#include <sstream>
#include <stdexcept>

#include "audio/smoothing.h"

namespace speechface::audio {

void ModelSettings::check() const {
  features.check();
  context.check();
  index.check();
  if (k < 1 || k > 64) throw std::invalid_argument("k (neighbours) must be 1..64");
  if (smooth_ms < 0 || smooth_ms > 1000)
    throw std::invalid_argument("smoothing must be 0..1000 ms");
}

std::string ModelSettings::describe() const {
  std::ostringstream s;
  s << to_string(features.kind) << ", context " << context.context << " step " << context.step
    << (context.causal ? " causal" : "")
    << (features.pitch_window == PitchWindow::kCentred ? ", centred F0 window" : "") << ", k " << k
    << ", smooth " << smooth_ms << " ms";
  return s.str();
}

ModelSettings causal_settings(ModelSettings settings) {
  settings.context.causal = true;
  settings.features.pitch_window = PitchWindow::kTrailing;
  return settings;
}

Model train_model(std::span<const TrainingTake> takes, const ModelSettings& settings,
                  const std::vector<std::string>& feature_names,
                  const std::vector<std::string>& param_names) {
  settings.check();
  if (takes.empty()) throw std::invalid_argument("training needs at least one take");
  Matrix all_features;
  for (const TrainingTake& t : takes) {
    if (t.features.rows != t.targets.rows) {
      throw std::invalid_argument("training take has " + std::to_string(t.features.rows) +
                                  " feature frames but " + std::to_string(t.targets.rows) +
                                  " target frames");
    }
    if (t.features.cols != feature_names.size() || t.targets.cols != param_names.size()) {
      throw std::invalid_argument("training take shape does not match the named features/params");
    }
    all_features.append_rows(t.features);
  }
  if (all_features.rows == 0) throw std::invalid_argument("training takes hold no frames");
  Model model;
  model.settings = settings;
  model.feature_names = feature_names;
  model.param_names = param_names;
  model.normalizer = Normalizer::fit(all_features);
  for (const TrainingTake& t : takes) {
    if (t.features.rows == 0) continue;
    Matrix normalised = t.features;
    model.normalizer.apply(normalised);
    model.inputs.append_rows(stack_context(normalised, settings.context));
    model.outputs.append_rows(t.targets);
  }
  return model;
}

Predictor::Predictor(Model model)
    : model_(std::move(model)), index_(model_.inputs, model_.settings.index) {
  if (model_.inputs.rows != model_.outputs.rows) {
    throw std::invalid_argument("model table inputs and outputs differ in length");
  }
}

void Predictor::predict_stacked(const float* stacked, float* out) const {
  const int k = model_.settings.k;
  size_t idx[64];
  float dist[64];
  index_.search(stacked, k, idx, dist);
  const size_t p = model_.outputs.cols;
  for (size_t c = 0; c < p; ++c) out[c] = 0.0f;
  for (int j = 0; j < k; ++j) {
    const float* v = model_.outputs.row(idx[j]);
    for (size_t c = 0; c < p; ++c) out[c] += v[c];
  }
  for (size_t c = 0; c < p; ++c) out[c] /= static_cast<float>(k);
}

Matrix Predictor::predict_raw(const Matrix& features) const {
  if (features.cols != model_.normalizer.dims()) {
    throw std::invalid_argument("the audio has " + std::to_string(features.cols) +
                                " features per frame but the model was trained on " +
                                std::to_string(model_.normalizer.dims()));
  }
  Matrix normalised = features;
  model_.normalizer.apply(normalised);
  const Matrix stacked = stack_context(normalised, model_.settings.context);
  Matrix out(features.rows, model_.outputs.cols);
  for (size_t r = 0; r < stacked.rows; ++r) predict_stacked(stacked.row(r), out.row(r));
  return out;
}

Matrix Predictor::predict(const Matrix& features) const {
  const int window =
      smoothing_window_frames(model_.settings.smooth_ms, model_.settings.features.blocks_per_s);
  return mean_filter(predict_raw(features), window, model_.settings.context.causal);
}

}  // namespace speechface::audio
