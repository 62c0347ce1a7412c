#include "audio/normalizer.h"

#include <cmath>
#include <stdexcept>

namespace speechface::audio {

Normalizer Normalizer::fit(const Matrix& frames) {
  if (frames.rows == 0) throw std::invalid_argument("Normalizer::fit: no frames");
  Normalizer n;
  n.mean.assign(frames.cols, 0.0f);
  n.scale.assign(frames.cols, 1.0f);
  for (size_t c = 0; c < frames.cols; ++c) {
    double sum = 0.0;
    for (size_t r = 0; r < frames.rows; ++r) sum += frames.at(r, c);
    const double mean = sum / static_cast<double>(frames.rows);
    double var = 0.0;
    for (size_t r = 0; r < frames.rows; ++r) {
      const double d = frames.at(r, c) - mean;
      var += d * d;
    }
    const double sd = std::sqrt(var / static_cast<double>(frames.rows));
    n.mean[c] = static_cast<float>(mean);
    n.scale[c] = sd < 1e-6 ? 1.0f : static_cast<float>(1.0 / sd);
  }
  return n;
}

void Normalizer::apply(float* row) const {
  for (size_t c = 0; c < mean.size(); ++c) row[c] = (row[c] - mean[c]) * scale[c];
}

void Normalizer::apply(Matrix& frames) const {
  if (frames.cols != mean.size()) {
    throw std::invalid_argument("Normalizer::apply: " + std::to_string(frames.cols) +
                                " features where the model has " + std::to_string(mean.size()));
  }
  for (size_t r = 0; r < frames.rows; ++r) apply(frames.row(r));
}

}  // namespace speechface::audio
