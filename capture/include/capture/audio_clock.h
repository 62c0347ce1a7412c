// The audio clock against the capture (video) clock. Sound cards and cameras
// drift apart by tens of ppm; slot boundaries stay on the video clock, so the
// sample that belongs to a time is found through a running least-squares fit
// of the microphone's (sample index, capture time) pairs, with forgetting so
// the estimate follows slow changes. Not thread-safe: the sync thread's.
#pragma once

#include <cstdint>

namespace speechface::capture {

class AudioClock {
 public:
  explicit AudioClock(int nominal_rate_hz, double memory_s = 20.0);

  void add(int64_t first_sample, int64_t t_ns);
  bool ready() const { return n_ > 0; }
  // The (fractional) device sample index at capture time t_ns.
  double sample_at(int64_t t_ns) const;
  // Drift of the audio clock against the capture clock, ppm (> 0: audio fast).
  double drift_ppm() const;

 private:
  int rate_;
  double memory_s_;
  // Fit sample = a + b·(t − t0) with exponentially weighted sums.
  int64_t t0_ = 0;
  double s0_ = 0;
  double w_ = 0, wx_ = 0, wy_ = 0, wxx_ = 0, wxy_ = 0;
  double last_x_ = 0;
  int64_t n_ = 0;
};

}  // namespace speechface::capture
