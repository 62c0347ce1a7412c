// F0 and voicing from a narrow-band analysis, §3.1.
//
// The paper uses "a narrow band analysis to identify tonal components" to decide
// whether a frame is periodic, aperiodic or mixed and to derive F0. We analyse a
// window three blocks long (50 ms, longer than the 1/60 s block, so harmonics
// down to 60 Hz are resolved; features.h says where it sits): its narrow-band
// power spectrum is turned into the autocorrelation (Wiener–Khinchin) and
// corrected for the window's own autocorrelation, as in Boersma (1993,
// "Accurate short-term analysis of the fundamental frequency and the
// harmonics-to-noise ratio"):
//   r(τ) = r_signal(τ) / r_window(τ), both normalised at τ = 0.
// Peaks in the F0 range are refined by parabolic interpolation; the period is
// the shortest lag whose peak reaches 90 % of the strongest one (multiples of
// the period correlate as well as the period itself, and better under jitter;
// the same idea as YIN's first-dip rule), and that peak is the strength. Strength ≥ 0.70 is
// periodic, ≥ 0.45 mixed (voiced fricatives, breathy voice), below that or under the silence level
// aperiodic. F0 is 0 Hz when aperiodic. One tracker per thread (it owns FFT buffers).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace speechface::audio {

namespace detail {
class Autocorrelation;
}

enum class Voicing : int { kInvalid = 0, kAperiodic = 1, kMixed = 2, kPeriodic = 3 };
const char* to_string(Voicing v);

struct PitchOptions {
  int sample_rate_hz = 16000;        // §3.1
  double window_s = 3.0 / 60.0;      // three blocks (features.h places them)
  double min_f0_hz = 60.0;           // covers low male voices
  double max_f0_hz = 500.0;          // covers high female and child voices
  double periodic_threshold = 0.70;  // strength for "periodic"
  double mixed_threshold = 0.45;     // strength for "mixed"
  double silence_dbfs = -60.0;       // RMS below this is silence (aperiodic)
  double subharmonic_ratio = 0.90;   // shortest peak at least this share of the best
  void check() const;
  size_t window_samples() const;
};

struct PitchEstimate {
  double f0_hz = 0.0;     // 0 when aperiodic
  double strength = 0.0;  // peak of the normalised autocorrelation, 0..1
  Voicing voicing = Voicing::kAperiodic;
};

class PitchTracker {
 public:
  explicit PitchTracker(const PitchOptions& options = {});
  ~PitchTracker();
  PitchTracker(const PitchTracker&) = delete;
  PitchTracker& operator=(const PitchTracker&) = delete;

  const PitchOptions& options() const { return options_; }
  size_t window_samples() const { return window_.size(); }
  // `samples` holds the window_samples() values analysed.
  PitchEstimate analyse(const float* samples);

 private:
  PitchOptions options_;
  std::vector<float> window_;           // Hann
  std::vector<float> window_autocorr_;  // normalised, per lag
  std::unique_ptr<detail::Autocorrelation> acf_;
  std::vector<float> lags_;
  size_t min_lag_;
  size_t max_lag_;
};

}  // namespace speechface::audio
