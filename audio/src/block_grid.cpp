#include "audio/block_grid.h"

#include <stdexcept>

namespace speechface::audio {
namespace {

int64_t floor_div(int64_t a, int64_t b) {
  const int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

}  // namespace

BlockGrid::BlockGrid(int64_t sample_rate_hz, int64_t blocks_per_s)
    : rate_(sample_rate_hz), bps_(blocks_per_s) {
  if (rate_ <= 0 || bps_ <= 0 || bps_ > rate_) {
    throw std::invalid_argument("BlockGrid: need 0 < blocks_per_s <= sample_rate_hz");
  }
}

int64_t BlockGrid::begin(int64_t k) const {
  // round(k·rate/bps) = floor((2·k·rate + bps) / (2·bps)), exact in integers.
  return floor_div(2 * k * rate_ + bps_, 2 * bps_);
}

int64_t BlockGrid::count(int64_t n_samples) const {
  if (n_samples <= 0) return 0;
  int64_t k = n_samples * bps_ / rate_;
  while (begin(k + 1) <= n_samples) ++k;
  while (k > 0 && begin(k) > n_samples) --k;
  return k;
}

int64_t BlockGrid::block_of(int64_t sample) const {
  int64_t k = floor_div(sample * bps_, rate_);
  while (begin(k + 1) <= sample) ++k;
  while (begin(k) > sample) --k;
  return k;
}

double BlockGrid::center_s(int64_t k) const {
  return 0.5 * static_cast<double>(begin(k) + end(k)) / static_cast<double>(rate_);
}

}  // namespace speechface::audio
