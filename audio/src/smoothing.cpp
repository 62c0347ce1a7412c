#include "audio/smoothing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace speechface::audio {

int smoothing_window_frames(double smooth_ms, int frames_per_s) {
  if (smooth_ms < 0) throw std::invalid_argument("smoothing window must be >= 0 ms");
  return 2 * static_cast<int>(std::floor(smooth_ms * frames_per_s / 2000.0 + 1e-9)) + 1;
}

Matrix mean_filter(const Matrix& frames, int window_frames, bool trailing) {
  if (window_frames < 1 || window_frames % 2 == 0) {
    throw std::invalid_argument("mean filter window must be odd and >= 1");
  }
  if (window_frames == 1) return frames;
  const auto half = static_cast<long long>(window_frames / 2);
  const auto n = static_cast<long long>(frames.rows);
  Matrix out(frames.rows, frames.cols);
  for (long long k = 0; k < n; ++k) {
    const long long lo = std::max(0LL, trailing ? k - 2 * half : k - half);
    const long long hi = trailing ? k : std::min(n - 1, k + half);
    for (size_t c = 0; c < frames.cols; ++c) {
      double sum = 0.0;
      for (long long j = lo; j <= hi; ++j) sum += frames.at(static_cast<size_t>(j), c);
      out.at(static_cast<size_t>(k), c) =
          static_cast<float>(sum / static_cast<double>(hi - lo + 1));
    }
  }
  return out;
}

}  // namespace speechface::audio
