// FFTW wrappers for the two spectral analyses the features need. Each object
// owns aligned buffers and a plan; plan creation is serialised (FFTW's planner
// is not thread-safe), execution is not shared: one object per thread.
#pragma once

#include <cstddef>

namespace speechface::audio::detail {

// Power spectrum |X(k)|², k = 0..n/2, of n real samples.
class PowerSpectrum {
 public:
  explicit PowerSpectrum(size_t n);
  ~PowerSpectrum();
  PowerSpectrum(const PowerSpectrum&) = delete;
  PowerSpectrum& operator=(const PowerSpectrum&) = delete;

  size_t size() const { return n_; }
  size_t bins() const { return n_ / 2 + 1; }
  // The n input samples; fill, then call compute().
  float* input() { return in_; }
  // Writes bins() values to `power`. The input is left untouched.
  void compute(float* power);

 private:
  size_t n_;
  float* in_;
  void* out_;  // fftwf_complex[bins]
  void* plan_;
};

// Autocorrelation r(τ), τ = 0..n/2, of the input (zero-padded to n) through the
// power spectrum (Wiener–Khinchin): the narrow-band spectrum and its inverse.
class Autocorrelation {
 public:
  explicit Autocorrelation(size_t n);
  ~Autocorrelation();
  Autocorrelation(const Autocorrelation&) = delete;
  Autocorrelation& operator=(const Autocorrelation&) = delete;

  size_t size() const { return n_; }
  float* input() { return in_; }
  // Writes n/2 + 1 lags to `r` (unnormalised). Overwrites the input.
  void compute(float* r);

 private:
  size_t n_;
  float* in_;
  float* real_out_;
  void* spectrum_;
  void* forward_;
  void* inverse_;
};

}  // namespace speechface::audio::detail
