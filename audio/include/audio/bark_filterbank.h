// Perceptual Critical Band Features (PCBF), §3.1: critical-band (Bark-scale)
// integration of the power spectrum, the first stage of PLP (Hermansky 1990).
//
// The paper gives neither band shapes nor edges. We take them from PLP:
//   Bark scale       z(f) = 6 · asinh(f / 600 Hz)                (Hermansky 1990, eq. 3)
//   band shape       Hermansky's critical-band masking curve Ψ, written as a weight
//                    over the bin's Bark distance d = z(f) − z_i from the centre:
//                      d < −2.5         0
//                      −2.5 ≤ d < −0.5  10^(d + 0.5)           (10 dB/Bark below)
//                      −0.5 ≤ d ≤ 0.5   1
//                      0.5 < d ≤ 1.3    10^(−2.5 (d − 0.5))    (25 dB/Bark above)
//                      d > 1.3          0
//                    (the shallow lower skirt is the upward spread of masking; same
//                    orientation as Ellis's rastamat fft2barkmx)
//   band centres     29 equally spaced on the Bark scale, z_i = i·Δ, i = 1..29,
//                    Δ = z(fs/2) / 30 (0.657 Bark at 16 kHz: 66 Hz ... 6.9 kHz)
//   output           10·log10(band energy + 1e-10), in dB. PLP's later stages
//                    (equal-loudness, cube-root, all-pole model) are not applied:
//                    the paper's PCBF are the "crude perceptually modified spectrum".
// Immutable after construction; apply() is thread-safe.
#pragma once

#include <cstddef>
#include <vector>

namespace speechface::audio {

double hz_to_bark(double hz);
double bark_to_hz(double bark);
// Hermansky's masking weight at Bark distance d = z(bin) − z(centre).
double critical_band_weight(double d_bark);

struct BarkOptions {
  int num_bands = 29;          // §3.1: 29 PCBF
  int fft_size = 512;          // zero-padded block of 267 samples at 16 kHz
  int sample_rate_hz = 16000;  // §3.1
  void check() const;
};

class BarkFilterbank {
 public:
  explicit BarkFilterbank(const BarkOptions& options = {});

  size_t num_bands() const { return bands_.size(); }
  size_t num_bins() const { return static_cast<size_t>(options_.fft_size / 2 + 1); }
  double center_hz(size_t band) const { return bands_[band].center_hz; }
  // power: num_bins() values of |X(k)|²; band_db: num_bands() outputs in dB.
  void apply(const float* power, float* band_db) const;

 private:
  struct Band {
    double center_hz;
    size_t first_bin;
    std::vector<float> weights;
  };
  BarkOptions options_;
  std::vector<Band> bands_;
};

}  // namespace speechface::audio
