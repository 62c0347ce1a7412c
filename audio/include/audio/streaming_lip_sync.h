// Live lip-sync from a stream of 16 kHz samples: the same features as the
// offline extractor (a block's features depend on the signal alone, so they
// are identical), the model's delay line and nearest-neighbour lookup, and the
// smoothing, one 1/60 s block at a time.
//
// A block's prediction comes out once everything it needs has arrived: the
// delay line's future taps (the paper's model: 5 blocks, 83 ms, §3.3; a causal
// model: none), for the centred 50 ms mean filter one block more (the paper's
// mode: 100 ms in all), and for a centred pitch window half the 50 ms window
// past the block's centre.
// In causal mode the mean filter looks back instead (the last 3 blocks).
// Not thread-safe: the audio worker's.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "audio/features.h"
#include "audio/model.h"

namespace speechface::audio {

struct LivePrediction {
  int64_t block = 0;             // block index since the stream began
  std::vector<float> params;     // the model's parameters (v1..v4)
  int64_t block_end_sample = 0;  // stream sample one past the block
};

class StreamingLipSync {
 public:
  // Takes a trained model (built for a paper or a causal delay line).
  explicit StreamingLipSync(std::shared_ptr<const Predictor> predictor);

  const Predictor& predictor() const { return *predictor_; }
  // How long after a block ends its prediction can come out, in samples.
  int64_t latency_samples() const;
  // Appends samples; predictions that became possible go to `out`.
  void push(const int16_t* samples, size_t n, std::vector<LivePrediction>& out);
  void reset();

 private:
  std::shared_ptr<const Predictor> predictor_;
  std::unique_ptr<FeatureExtractor> extractor_;
  std::vector<int> taps_;
  int future_;       // delay-line look-ahead, blocks
  int smooth_half_;  // mean filter half width, blocks
  bool causal_;
  std::vector<float> buffer_;  // samples [buffer_first_, buffer_first_ + size)
  int64_t buffer_first_ = 0;
  int64_t next_feature_block_ = 0;
  Matrix features_;  // normalised features of blocks [features_first_, ...)
  int64_t features_first_ = 0;
  int64_t next_raw_ = 0;                                    // next block to look up
  std::deque<std::pair<int64_t, std::vector<float>>> raw_;  // unsmoothed predictions
  int64_t next_out_ = 0;
};

}  // namespace speechface::audio
