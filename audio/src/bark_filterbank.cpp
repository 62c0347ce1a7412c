#include "audio/bark_filterbank.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace speechface::audio {

double hz_to_bark(double hz) {
  return 6.0 * std::asinh(hz / 600.0);
}
double bark_to_hz(double bark) {
  return 600.0 * std::sinh(bark / 6.0);
}

double critical_band_weight(double d) {
  if (d < -2.5 || d > 1.3) return 0.0;
  if (d < -0.5) return std::pow(10.0, d + 0.5);
  if (d <= 0.5) return 1.0;
  return std::pow(10.0, -2.5 * (d - 0.5));
}

void BarkOptions::check() const {
  if (num_bands < 1 || num_bands > 128) {
    throw std::invalid_argument("Bark filterbank: num_bands must be 1..128, not " +
                                std::to_string(num_bands));
  }
  if (fft_size < 64 || (fft_size & (fft_size - 1)) != 0) {
    throw std::invalid_argument("Bark filterbank: fft_size must be a power of two >= 64");
  }
  if (sample_rate_hz < 4000) throw std::invalid_argument("Bark filterbank: rate below 4 kHz");
}

BarkFilterbank::BarkFilterbank(const BarkOptions& options) : options_(options) {
  options_.check();
  const double nyquist_bark = hz_to_bark(options_.sample_rate_hz / 2.0);
  const double spacing = nyquist_bark / (options_.num_bands + 1);
  const double bin_hz = static_cast<double>(options_.sample_rate_hz) / options_.fft_size;
  for (int i = 1; i <= options_.num_bands; ++i) {
    const double z_c = i * spacing;
    Band band{bark_to_hz(z_c), 0, {}};
    bool started = false;
    for (size_t k = 0; k < num_bins(); ++k) {
      const double w = critical_band_weight(hz_to_bark(k * bin_hz) - z_c);
      if (w <= 0.0) {
        if (started) break;
        continue;
      }
      if (!started) {
        band.first_bin = k;
        started = true;
      }
      band.weights.push_back(static_cast<float>(w));
    }
    bands_.push_back(std::move(band));
  }
}

void BarkFilterbank::apply(const float* power, float* band_db) const {
  for (size_t b = 0; b < bands_.size(); ++b) {
    const Band& band = bands_[b];
    double energy = 0.0;
    for (size_t j = 0; j < band.weights.size(); ++j) {
      energy += static_cast<double>(band.weights[j]) * power[band.first_bin + j];
    }
    band_db[b] = static_cast<float>(10.0 * std::log10(energy + 1e-10));
  }
}

}  // namespace speechface::audio
