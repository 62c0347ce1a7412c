#include "audio/features.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "audio/lpc.h"
#include "fft.h"

namespace speechface::audio {

std::string_view to_string(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::kPcbf:
      return "pcbf";
    case FeatureKind::kLpc:
      return "lpc";
    default:
      return "invalid";
  }
}

FeatureKind parse_feature_kind(std::string_view text) {
  if (text == "pcbf") return FeatureKind::kPcbf;
  if (text == "lpc") return FeatureKind::kLpc;
  throw std::invalid_argument("unknown feature kind '" + std::string(text) + "': use pcbf or lpc");
}

void FeatureOptions::check() const {
  if (kind != FeatureKind::kPcbf && kind != FeatureKind::kLpc) {
    throw std::invalid_argument("features: kind must be pcbf or lpc");
  }
  if (sample_rate_hz < 8000) throw std::invalid_argument("features: rate below 8 kHz");
  if (blocks_per_s < 1 || blocks_per_s > sample_rate_hz / 64) {
    throw std::invalid_argument("features: blocks_per_s out of range");
  }
  if (!(pre_emphasis >= 0.0 && pre_emphasis < 1.0)) {
    throw std::invalid_argument("features: pre-emphasis must be in [0, 1)");
  }
  if (lpc_order < 1 || lpc_order > 64) throw std::invalid_argument("features: lpc order 1..64");
  if (pitch_window != PitchWindow::kCentred && pitch_window != PitchWindow::kTrailing) {
    throw std::invalid_argument("features: the pitch window is centred or trailing");
  }
  const int block = (sample_rate_hz + blocks_per_s - 1) / blocks_per_s;
  if (fft_size < block) {
    throw std::invalid_argument("features: fft_size must hold a whole block (" +
                                std::to_string(block) + " samples)");
  }
  BarkOptions{num_bands, fft_size, sample_rate_hz}.check();
  PitchOptions p = pitch;
  p.sample_rate_hz = sample_rate_hz;
  p.check();
}

size_t FeatureOptions::dims() const {
  return static_cast<size_t>(kind == FeatureKind::kLpc ? lpc_order : num_bands) + 2;
}

std::vector<std::string> FeatureOptions::names() const {
  std::vector<std::string> out;
  const bool lpc = kind == FeatureKind::kLpc;
  const int n = lpc ? lpc_order : num_bands;
  char name[16];
  for (int i = 1; i <= n; ++i) {
    std::snprintf(name, sizeof name, lpc ? "lpc%02d" : "cb%02d", i);
    out.emplace_back(name);
  }
  out.emplace_back("f0_hz");
  out.emplace_back("energy_db");
  return out;
}

struct FeatureExtractor::Scratch {
  Scratch(const FeatureOptions& o, const PitchOptions& p)
      : spectrum(static_cast<size_t>(o.fft_size)),
        bark(BarkOptions{o.num_bands, o.fft_size, o.sample_rate_hz}),
        pitch(p),
        power(spectrum.bins()),
        block(static_cast<size_t>(o.fft_size)),
        pitch_window(pitch.window_samples()),
        autocorr(static_cast<size_t>(o.lpc_order) + 1),
        lpc(static_cast<size_t>(o.lpc_order)) {}
  detail::PowerSpectrum spectrum;
  BarkFilterbank bark;
  PitchTracker pitch;
  std::vector<float> power;
  std::vector<float> block;
  std::vector<float> pitch_window;
  std::vector<double> autocorr;
  std::vector<double> lpc;
  std::vector<float> hamming;  // cached for the last block length
};

FeatureExtractor::FeatureExtractor(const FeatureOptions& options)
    : options_(options), grid_(options.sample_rate_hz, options.blocks_per_s) {
  options_.check();
  options_.pitch.sample_rate_hz = options_.sample_rate_hz;
  names_ = options_.names();
  scratch_ = std::make_unique<Scratch>(options_, options_.pitch);
}

FeatureExtractor::~FeatureExtractor() = default;

int64_t FeatureExtractor::history_samples() const {
  const auto w = static_cast<int64_t>(scratch_->pitch.window_samples());
  // One sample for pre-emphasis, or the pitch window before the block.
  if (options_.pitch_window == PitchWindow::kTrailing) return std::max<int64_t>(1, w);
  return std::max<int64_t>(1, w / 2);
}

int64_t FeatureExtractor::lookahead_samples() const {
  if (options_.pitch_window == PitchWindow::kTrailing) return 0;  // it ends with the block
  // The pitch window is centred on the block: it reaches half a window past the
  // centre, i.e. half a window less half the (shortest) block past its end.
  const auto half_window = static_cast<int64_t>(scratch_->pitch.window_samples() / 2);
  const int64_t shortest_block = grid_.sample_rate_hz() / grid_.blocks_per_s();
  return std::max<int64_t>(0, half_window - shortest_block / 2);
}

void FeatureExtractor::compute_block(const SignalView& signal, int64_t k, float* out,
                                     PitchEstimate* pitch_out) {
  Scratch& s = *scratch_;
  const int64_t b = grid_.begin(k);
  const auto len = static_cast<size_t>(grid_.length(k));

  // Energy of the raw block (dBFS).
  double sum_sq = 0.0;
  for (size_t i = 0; i < len; ++i) {
    const double x = signal.at(b + static_cast<int64_t>(i));
    sum_sq += x * x;
  }
  const float energy_db = static_cast<float>(10.0 * std::log10(sum_sq / len + 1e-10));

  // Pre-emphasis (§3.1) and Hamming window over the block's own length.
  if (s.hamming.size() != len) {
    s.hamming.resize(len);
    for (size_t i = 0; i < len; ++i) {
      s.hamming[i] =
          static_cast<float>(0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * i / (len - 1)));
    }
  }
  const auto a = static_cast<float>(options_.pre_emphasis);
  float prev = signal.at(b - 1);
  for (size_t i = 0; i < len; ++i) {
    const float x = signal.at(b + static_cast<int64_t>(i));
    s.block[i] = (x - a * prev) * s.hamming[i];
    prev = x;
  }

  const size_t n_spectral = options_.dims() - 2;
  if (options_.kind == FeatureKind::kPcbf) {
    float* in = s.spectrum.input();
    std::copy(s.block.begin(), s.block.begin() + static_cast<std::ptrdiff_t>(len), in);
    std::fill(in + len, in + s.spectrum.size(), 0.0f);
    s.spectrum.compute(s.power.data());
    s.bark.apply(s.power.data(), out);
  } else {
    autocorrelation(s.block.data(), len, options_.lpc_order, s.autocorr.data());
    levinson_durbin(s.autocorr.data(), options_.lpc_order, s.lpc.data());
    for (size_t i = 0; i < n_spectral; ++i) out[i] = static_cast<float>(s.lpc[i]);
  }

  // Narrow-band F0 on the window centred on the block, or ending with it.
  const auto w = static_cast<int64_t>(s.pitch_window.size());
  const int64_t w0 = options_.pitch_window == PitchWindow::kTrailing
                         ? grid_.end(k) - w
                         : (b + grid_.end(k)) / 2 - w / 2;
  if (w0 >= signal.first && w0 + w <= signal.first + signal.size) {
    std::copy(signal.samples + (w0 - signal.first), signal.samples + (w0 - signal.first) + w,
              s.pitch_window.begin());
  } else {
    for (int64_t i = 0; i < w; ++i) s.pitch_window[static_cast<size_t>(i)] = signal.at(w0 + i);
  }
  const PitchEstimate p = s.pitch.analyse(s.pitch_window.data());
  out[n_spectral] = static_cast<float>(p.f0_hz);
  out[n_spectral + 1] = energy_db;
  if (pitch_out) *pitch_out = p;
}

BlockFeatures FeatureExtractor::compute(std::span<const float> signal) {
  const int64_t n = grid_.count(static_cast<int64_t>(signal.size()));
  BlockFeatures out;
  out.values = Matrix(static_cast<size_t>(n), dims());
  out.voicing.resize(static_cast<size_t>(n));
  const SignalView view{signal.data(), 0, static_cast<int64_t>(signal.size())};
  for (int64_t k = 0; k < n; ++k) {
    PitchEstimate p;
    compute_block(view, k, out.values.row(static_cast<size_t>(k)), &p);
    out.voicing[static_cast<size_t>(k)] = p.voicing;
  }
  return out;
}

}  // namespace speechface::audio
