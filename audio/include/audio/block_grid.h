// The analysis grid of §3.1: non-overlapping blocks of 1/60 s.
//
// Block k covers samples [begin(k), begin(k+1)) with begin(k) = round(k·rate/60),
// computed in integers, so at 16 kHz the blocks are 267, 266, 267, ... samples
// (800 per 3 blocks) and never drift, however long the recording. Only complete
// blocks are counted; a tail shorter than its block is not analysed.
#pragma once

#include <cstdint>

namespace speechface::audio {

class BlockGrid {
 public:
  // §3.1: 16 kHz speech in 1/60 s blocks, one per video frame at 60 fps.
  explicit BlockGrid(int64_t sample_rate_hz = 16000, int64_t blocks_per_s = 60);

  int64_t sample_rate_hz() const { return rate_; }
  int64_t blocks_per_s() const { return bps_; }

  // First sample of block k (any k, negative included).
  int64_t begin(int64_t k) const;
  // One past the last sample of block k.
  int64_t end(int64_t k) const { return begin(k + 1); }
  int64_t length(int64_t k) const { return end(k) - begin(k); }
  // Number of complete blocks in a signal of n samples.
  int64_t count(int64_t n_samples) const;
  // Block that holds sample s.
  int64_t block_of(int64_t sample) const;
  // Time of the block's centre, in seconds from sample 0.
  double center_s(int64_t k) const;

 private:
  int64_t rate_;
  int64_t bps_;
};

}  // namespace speechface::audio
