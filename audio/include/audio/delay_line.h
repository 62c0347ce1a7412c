// The tapped delay line of §3.3: each frame k is represented by the features of
// frames [k − n, ..., k, ..., k + n] sub-sampled by `step`, so the paper's n = 5
// with 5:1 sub-sampling gives taps {−5, 0, +5}: [a(k−5), a(k), a(k+5)], 93 values
// for 31 features. At the edges of a take the frame index is clamped to the
// first / last frame (the take's own edge is repeated, never another take's).
// The causal variant uses the same number of taps looking only back:
// {−2n, ..., −step, 0}, for live use without look-ahead.
#pragma once

#include <vector>

#include "audio/matrix.h"

namespace speechface::audio {

struct ContextOptions {
  int context = 5;      // §3.3: n = 5, 83 ms into the past and the future
  int step = 5;         // §3.3: dynamics sub-sampled 5:1
  bool causal = false;  // look only back: taps −2n .. 0
  // Throws unless context ≥ 0, step ≥ 1 and step divides context (or context is 0).
  void check() const;
  std::vector<int> offsets() const;
  // Frames of look-ahead the taps need (0 when causal).
  int lookahead_frames() const;
};

// Stacks rows of `frames` by the taps of `options`: rows × (cols · taps).
Matrix stack_context(const Matrix& frames, const ContextOptions& options);
// One stacked row for frame k into out[0 .. cols · taps).
void stack_frame(const Matrix& frames, size_t k, const std::vector<int>& offsets, float* out);

}  // namespace speechface::audio
