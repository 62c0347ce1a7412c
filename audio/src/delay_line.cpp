#include "audio/delay_line.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace speechface::audio {

void ContextOptions::check() const {
  if (context < 0 || step < 1) {
    throw std::invalid_argument("context must be >= 0 and step >= 1");
  }
  if (context > 0 && context % step != 0) {
    throw std::invalid_argument("step (" + std::to_string(step) + ") must divide context (" +
                                std::to_string(context) + ")");
  }
}

std::vector<int> ContextOptions::offsets() const {
  check();
  std::vector<int> taps;
  for (int o = -context; o <= context; o += step) taps.push_back(causal ? o - context : o);
  return taps;
}

int ContextOptions::lookahead_frames() const {
  return causal ? 0 : context;
}

void stack_frame(const Matrix& frames, size_t k, const std::vector<int>& offsets, float* out) {
  const auto last = static_cast<long long>(frames.rows) - 1;
  for (int o : offsets) {
    const auto j = static_cast<size_t>(std::clamp(static_cast<long long>(k) + o, 0LL, last));
    std::copy(frames.row(j), frames.row(j) + frames.cols, out);
    out += frames.cols;
  }
}

Matrix stack_context(const Matrix& frames, const ContextOptions& options) {
  const std::vector<int> taps = options.offsets();
  Matrix out(frames.rows, frames.cols * taps.size());
  for (size_t k = 0; k < frames.rows; ++k) stack_frame(frames, k, taps, out.row(k));
  return out;
}

}  // namespace speechface::audio
