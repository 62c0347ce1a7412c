#include "audio/level_meter.h"

#include <algorithm>
#include <cmath>

namespace speechface::audio {

LevelMeter::LevelMeter(double fall_db_per_s) : fall_db_per_s_(fall_db_per_s) {}

double LevelMeter::add(std::span<const int16_t> block, int rate_hz) {
  if (block.empty() || rate_hz <= 0) return db_;
  double sum = 0;
  for (const int16_t s : block) sum += static_cast<double>(s) * s;
  const double rms = std::sqrt(sum / static_cast<double>(block.size())) / 32768.0;
  const double level = std::max(kFloorDb, 20.0 * std::log10(rms + 1e-6));
  const double fallen = db_ - fall_db_per_s_ * static_cast<double>(block.size()) / rate_hz;
  db_ = std::max({level, fallen, kFloorDb});
  return db_;
}

}  // namespace speechface::audio
