#include "audio/pitch.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fft.h"

namespace speechface::audio {

const char* to_string(Voicing v) {
  switch (v) {
    case Voicing::kAperiodic:
      return "aperiodic";
    case Voicing::kMixed:
      return "mixed";
    case Voicing::kPeriodic:
      return "periodic";
    default:
      return "invalid";
  }
}

void PitchOptions::check() const {
  if (!(min_f0_hz > 0 && max_f0_hz > min_f0_hz && max_f0_hz < sample_rate_hz / 4.0)) {
    throw std::invalid_argument("pitch: need 0 < min_f0 < max_f0 < rate/4");
  }
  if (window_s * min_f0_hz < 2.0) {
    throw std::invalid_argument("pitch: the window must hold at least two periods of min_f0");
  }
  if (!(subharmonic_ratio > 0.5 && subharmonic_ratio <= 1.0)) {
    throw std::invalid_argument("pitch: subharmonic_ratio must be in (0.5, 1]");
  }
  if (!(mixed_threshold > 0 && periodic_threshold > mixed_threshold && periodic_threshold < 1)) {
    throw std::invalid_argument("pitch: need 0 < mixed_threshold < periodic_threshold < 1");
  }
}

size_t PitchOptions::window_samples() const {
  return static_cast<size_t>(std::lround(window_s * sample_rate_hz));
}

PitchTracker::PitchTracker(const PitchOptions& options) : options_(options) {
  options_.check();
  const size_t n = options_.window_samples();
  window_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    window_[i] = static_cast<float>(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (i + 0.5) / n));
  }
  min_lag_ = static_cast<size_t>(std::floor(options_.sample_rate_hz / options_.max_f0_hz));
  max_lag_ = static_cast<size_t>(std::ceil(options_.sample_rate_hz / options_.min_f0_hz));
  size_t fft = 1;
  while (fft < n + max_lag_ + 2) fft *= 2;  // no circular wrap up to max_lag
  acf_ = std::make_unique<detail::Autocorrelation>(fft);
  lags_.resize(fft / 2 + 1);
  // The window's own normalised autocorrelation.
  std::copy(window_.begin(), window_.end(), acf_->input());
  std::fill(acf_->input() + n, acf_->input() + fft, 0.0f);
  acf_->compute(lags_.data());
  window_autocorr_.resize(max_lag_ + 2);
  for (size_t t = 0; t < window_autocorr_.size(); ++t) {
    window_autocorr_[t] = lags_[t] / lags_[0];
  }
}

PitchTracker::~PitchTracker() = default;

PitchEstimate PitchTracker::analyse(const float* samples) {
  const size_t n = window_.size();
  double mean = 0.0;
  for (size_t i = 0; i < n; ++i) mean += samples[i];
  mean /= static_cast<double>(n);
  double power = 0.0;
  float* in = acf_->input();
  for (size_t i = 0; i < n; ++i) {
    const double x = samples[i] - mean;
    power += x * x;
    in[i] = static_cast<float>(x) * window_[i];
  }
  std::fill(in + n, in + acf_->size(), 0.0f);
  PitchEstimate est;
  const double rms_db = 10.0 * std::log10(power / static_cast<double>(n) + 1e-20);
  if (rms_db < options_.silence_dbfs) return est;

  acf_->compute(lags_.data());
  if (lags_[0] <= 0.0f) return est;
  const float r0 = lags_[0];
  auto r = [&](size_t t) { return lags_[t] / r0 / window_autocorr_[t]; };

  // Candidate peaks, refined by parabolic interpolation through (t-1, t, t+1).
  struct Peak {
    double lag, value;
  };
  Peak peaks[64];
  size_t n_peaks = 0;
  double best = 0.0;
  for (size_t t = std::max<size_t>(min_lag_, 2); t <= max_lag_ && n_peaks < 64; ++t) {
    const double c = r(t);
    const double prev = r(t - 1);
    const double next = r(t + 1);
    if (!(c > prev && c >= next) || c <= 0.0) continue;
    const double denom = prev - 2.0 * c + next;
    const double shift = denom < 0.0 ? 0.5 * (prev - next) / denom : 0.0;
    const Peak p{static_cast<double>(t) + shift, std::min(1.0, c - 0.25 * (prev - next) * shift)};
    peaks[n_peaks++] = p;
    best = std::max(best, p.value);
  }
  // The shortest lag whose peak is nearly as strong as the strongest: a period's
  // multiples correlate as well as the period itself (better, with jitter).
  for (size_t i = 0; i < n_peaks; ++i) {
    if (peaks[i].value >= options_.subharmonic_ratio * best) {
      est.strength = peaks[i].value;
      est.f0_hz = options_.sample_rate_hz / peaks[i].lag;
      break;
    }
  }
  if (est.strength >= options_.periodic_threshold) {
    est.voicing = Voicing::kPeriodic;
  } else if (est.strength >= options_.mixed_threshold) {
    est.voicing = Voicing::kMixed;
  } else {
    est.voicing = Voicing::kAperiodic;
    est.f0_hz = 0.0;
  }
  return est;
}

}  // namespace speechface::audio
