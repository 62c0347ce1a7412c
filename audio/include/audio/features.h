// The acoustic feature vector of §3.1, one per 1/60 s block.
//
//   pcbf: 29 Perceptual Critical Band Features + F0 + frame energy = 31 values
//   lpc:  16 LPC coefficients + F0 + frame energy = 18 values (Table 2's comparison)
//
// Per block: pre-emphasis 1 − 0.97 z⁻¹ (continuing from the sample before the
// block), Hamming window over the block's own length, zero-padded 512-point
// power spectrum → Bark filterbank (bark_filterbank.h), or autocorrelation →
// Levinson–Durbin (lpc.h). F0 comes from the 50 ms narrow-band window that
// ends with the block (pitch.h), so that a block's features need nothing after
// it; the window centred on the block is an option (on the demo corpus it
// scored the same, ρ 0.9757 against 0.9754, and it adds 17 ms of live
// look-ahead to every model). Energy is 10·log10
// of the mean square of the raw block, in dBFS. A block is a function of the
// signal alone (samples outside the signal count as zero), so streaming and
// whole-file analysis agree exactly. One extractor per thread.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "audio/bark_filterbank.h"
#include "audio/block_grid.h"
#include "audio/matrix.h"
#include "audio/pitch.h"

namespace speechface::audio {

enum class FeatureKind : int { kInvalid = 0, kPcbf = 1, kLpc = 2 };
std::string_view to_string(FeatureKind kind);
// "pcbf" or "lpc"; throws naming the accepted values otherwise.
FeatureKind parse_feature_kind(std::string_view text);

// Where the F0 window sits: ending with the block (no look-ahead, the default),
// or centred on it (17 ms of look-ahead at 60 blocks/s; §3.1 does not say).
enum class PitchWindow : int { kCentred = 0, kTrailing = 1 };

struct FeatureOptions {
  FeatureKind kind = FeatureKind::kPcbf;
  int sample_rate_hz = 16000;  // §3.1: speech sampled at 16 kHz
  int blocks_per_s = 60;       // §3.1: blocks of 1/60 s, no overlap
  double pre_emphasis = 0.97;  // §3.1: H(z) = 1 − a z⁻¹, a = 0.97
  int num_bands = 29;          // §3.1: 29 PCBF
  int lpc_order = 16;          // see lpc.h
  int fft_size = 512;
  PitchOptions pitch;  // F0 and voicing, see pitch.h
  PitchWindow pitch_window = PitchWindow::kTrailing;
  void check() const;
  size_t dims() const;
  std::vector<std::string> names() const;
};

// A window onto a signal: samples [first, first + size); zero outside.
struct SignalView {
  const float* samples = nullptr;
  int64_t first = 0;
  int64_t size = 0;
  float at(int64_t i) const { return (i >= first && i < first + size) ? samples[i - first] : 0.0f; }
};

struct BlockFeatures {
  Matrix values;                 // blocks × dims
  std::vector<Voicing> voicing;  // per block
};

class FeatureExtractor {
 public:
  explicit FeatureExtractor(const FeatureOptions& options = {});
  ~FeatureExtractor();
  FeatureExtractor(const FeatureExtractor&) = delete;
  FeatureExtractor& operator=(const FeatureExtractor&) = delete;

  const FeatureOptions& options() const { return options_; }
  const BlockGrid& grid() const { return grid_; }
  size_t dims() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  // Samples needed before a block's first sample and after its last one.
  int64_t history_samples() const;
  int64_t lookahead_samples() const;

  // Features of block k into out[0..dims()).
  void compute_block(const SignalView& signal, int64_t k, float* out,
                     PitchEstimate* pitch = nullptr);
  // Every complete block of a signal at options().sample_rate_hz.
  BlockFeatures compute(std::span<const float> signal);

 private:
  struct Scratch;
  FeatureOptions options_;
  BlockGrid grid_;
  std::vector<std::string> names_;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace speechface::audio
