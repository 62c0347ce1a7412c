#include "capture/audio_clock.h"

#include <cmath>

namespace speechface::capture {

AudioClock::AudioClock(int nominal_rate_hz, double memory_s)
    : rate_(nominal_rate_hz), memory_s_(memory_s) {}

void AudioClock::add(int64_t first_sample, int64_t t_ns) {
  if (n_ == 0) {
    t0_ = t_ns;
    s0_ = static_cast<double>(first_sample);
  }
  const double x = static_cast<double>(t_ns - t0_) * 1e-9;   // s
  const double y = static_cast<double>(first_sample) - s0_;  // samples
  const double decay = n_ == 0 ? 1.0 : std::exp(-(x - last_x_) / memory_s_);
  w_ = w_ * decay + 1;
  wx_ = wx_ * decay + x;
  wy_ = wy_ * decay + y;
  wxx_ = wxx_ * decay + x * x;
  wxy_ = wxy_ * decay + x * y;
  last_x_ = x;
  ++n_;
}

double AudioClock::sample_at(int64_t t_ns) const {
  const double x = static_cast<double>(t_ns - t0_) * 1e-9;
  const double det = w_ * wxx_ - wx_ * wx_;
  // Until the fit is determined (a second of data), use the nominal rate.
  if (n_ < 2 || last_x_ < 1.0 || det <= 1e-12) {
    return s0_ + wy_ / std::max(w_, 1.0) + (x - wx_ / std::max(w_, 1.0)) * rate_;
  }
  const double b = (w_ * wxy_ - wx_ * wy_) / det;
  const double a = (wy_ - b * wx_) / w_;
  return s0_ + a + b * x;
}

double AudioClock::drift_ppm() const {
  const double det = w_ * wxx_ - wx_ * wx_;
  if (n_ < 2 || last_x_ < 1.0 || det <= 1e-12) return 0.0;
  const double b = (w_ * wxy_ - wx_ * wy_) / det;
  return (b / rate_ - 1.0) * 1e6;
}

}  // namespace speechface::capture
