// The microphone's level as a meter shows it (dBFS): it rises at once to a
// block's RMS level and falls back slowly, as a peak programme meter's return
// (IEC 60268-10 type I: 20 dB in 1.7 s). So the reading holds through the
// gaps between syllables instead of dropping to silence every 1/60 s block,
// and a voice that stops is seen fading.
#pragma once

#include <cstdint>
#include <span>

namespace speechface::audio {

class LevelMeter {
 public:
  static constexpr double kFloorDb = -120.0;         // silence, and the reading at first
  static constexpr double kFallDbPerS = 20.0 / 1.7;  // IEC 60268-10 type I return

  explicit LevelMeter(double fall_db_per_s = kFallDbPerS);
  // The reading after a block of 16-bit samples at `rate_hz`.
  double add(std::span<const int16_t> block, int rate_hz);
  double db() const { return db_; }

 private:
  double fall_db_per_s_;
  double db_ = kFloorDb;
};

}  // namespace speechface::audio
