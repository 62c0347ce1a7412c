// Per-dimension z-scoring of the base features with training statistics.
//
// The paper is silent on scaling; without it the Euclidean distance of §3.3 is
// dominated by F0 in Hz (hundreds) over band levels in dB and LPC coefficients
// (order one). Each base feature is mapped to (x − mean) / std over all
// training frames; a constant feature (std < 1e-6) keeps a scale of 1.
#pragma once

#include <vector>

#include "audio/matrix.h"

namespace speechface::audio {

struct Normalizer {
  std::vector<float> mean;
  std::vector<float> scale;  // 1 / std

  static Normalizer fit(const Matrix& frames);
  size_t dims() const { return mean.size(); }
  // In place, rows of width dims().
  void apply(Matrix& frames) const;
  void apply(float* row) const;
};

}  // namespace speechface::audio
