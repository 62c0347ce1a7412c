#include "fft.h"

#include <fftw3.h>

#include <algorithm>
#include <mutex>
#include <new>

namespace speechface::audio::detail {
namespace {

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

template <typename T>
T* alloc(size_t n) {
  auto* p = static_cast<T*>(fftwf_malloc(sizeof(T) * n));
  if (!p) throw std::bad_alloc();
  return p;
}

}  // namespace

PowerSpectrum::PowerSpectrum(size_t n) : n_(n) {
  in_ = alloc<float>(n_);
  auto* out = alloc<fftwf_complex>(bins());
  out_ = out;
  std::fill(in_, in_ + n_, 0.0f);
  std::lock_guard lock(planner_mutex());
  plan_ =
      fftwf_plan_dft_r2c_1d(static_cast<int>(n_), in_, out, FFTW_ESTIMATE | FFTW_PRESERVE_INPUT);
}

PowerSpectrum::~PowerSpectrum() {
  {
    std::lock_guard lock(planner_mutex());
    fftwf_destroy_plan(static_cast<fftwf_plan>(plan_));
  }
  fftwf_free(out_);
  fftwf_free(in_);
}

void PowerSpectrum::compute(float* power) {
  fftwf_execute(static_cast<fftwf_plan>(plan_));
  const auto* out = static_cast<const fftwf_complex*>(out_);
  for (size_t k = 0; k < bins(); ++k) power[k] = out[k][0] * out[k][0] + out[k][1] * out[k][1];
}

Autocorrelation::Autocorrelation(size_t n) : n_(n) {
  in_ = alloc<float>(n_);
  real_out_ = alloc<float>(n_);
  auto* spec = alloc<fftwf_complex>(n_ / 2 + 1);
  spectrum_ = spec;
  std::fill(in_, in_ + n_, 0.0f);
  std::lock_guard lock(planner_mutex());
  forward_ = fftwf_plan_dft_r2c_1d(static_cast<int>(n_), in_, spec, FFTW_ESTIMATE);
  inverse_ = fftwf_plan_dft_c2r_1d(static_cast<int>(n_), spec, real_out_, FFTW_ESTIMATE);
}

Autocorrelation::~Autocorrelation() {
  {
    std::lock_guard lock(planner_mutex());
    fftwf_destroy_plan(static_cast<fftwf_plan>(forward_));
    fftwf_destroy_plan(static_cast<fftwf_plan>(inverse_));
  }
  fftwf_free(spectrum_);
  fftwf_free(real_out_);
  fftwf_free(in_);
}

void Autocorrelation::compute(float* r) {
  fftwf_execute(static_cast<fftwf_plan>(forward_));
  auto* spec = static_cast<fftwf_complex*>(spectrum_);
  for (size_t k = 0; k <= n_ / 2; ++k) {
    spec[k][0] = spec[k][0] * spec[k][0] + spec[k][1] * spec[k][1];
    spec[k][1] = 0.0f;
  }
  fftwf_execute(static_cast<fftwf_plan>(inverse_));
  const float scale = 1.0f / static_cast<float>(n_);
  for (size_t t = 0; t <= n_ / 2; ++t) r[t] = real_out_[t] * scale;
}

}  // namespace speechface::audio::detail
