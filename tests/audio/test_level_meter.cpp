// The level meter: a full-scale sine reads -3 dBFS, the reading rises at once
// and falls back 20 dB in 1.7 s of silence, and never below silence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "audio/level_meter.h"

namespace speechface::audio {
namespace {

constexpr int kRate = 16000;
constexpr size_t kBlock = kRate / 60;  // one video frame's audio: 266 samples
constexpr double kBlockFallDb = LevelMeter::kFallDbPerS * kBlock / kRate;

std::vector<int16_t> sine(double amplitude) {
  std::vector<int16_t> x(kBlock);
  for (size_t i = 0; i < x.size(); ++i)  // 600 Hz: whole periods in a block
    x[i] = static_cast<int16_t>(
        std::lround(amplitude * 32767.0 * std::sin(2 * std::numbers::pi * 600.0 * i / kRate)));
  return x;
}

TEST(LevelMeter, ReadsTheRmsLevelOfALoudBlockAtOnce) {
  LevelMeter m;
  EXPECT_EQ(m.db(), LevelMeter::kFloorDb);
  EXPECT_NEAR(m.add(sine(1.0), kRate), -3.01, 0.02);  // a full-scale sine's RMS: 1/sqrt(2)
  LevelMeter quiet;
  EXPECT_NEAR(quiet.add(sine(0.01), kRate), -43.01, 0.05);  // 40 dB below
}

TEST(LevelMeter, FallsBackTwentyDecibelsInOnePointSevenSecondsOfSilence) {
  LevelMeter m;
  m.add(sine(1.0), kRate);
  const std::vector<int16_t> silence(kBlock, 0);
  double db = 0;
  const int blocks = static_cast<int>(std::lround(1.7 * kRate / kBlock));  // 102
  for (int b = 0; b < blocks; ++b) db = m.add(silence, kRate);
  EXPECT_NEAR(db, -23.01, 0.1);
  EXPECT_NEAR(db, -3.01 - blocks * kBlockFallDb, 0.02);
  // A gap between syllables (0.1 s) takes only a decibel or so off the reading.
  LevelMeter speech;
  speech.add(sine(0.3), kRate);
  const double talking = speech.db();
  for (int b = 0; b < 6; ++b) speech.add(silence, kRate);
  EXPECT_NEAR(speech.db(), talking - 6 * kBlockFallDb, 1e-9);
  EXPECT_GT(speech.db(), talking - 1.5);
  // A louder block than the reading takes over at once.
  EXPECT_NEAR(speech.add(sine(1.0), kRate), -3.01, 0.02);
  for (int b = 0; b < 60 * 30; ++b) db = m.add(silence, kRate);  // half a minute
  EXPECT_EQ(db, LevelMeter::kFloorDb);
}

TEST(LevelMeter, AnEmptyBlockLeavesTheReading) {
  LevelMeter m;
  m.add(sine(1.0), kRate);
  EXPECT_NEAR(m.add({}, kRate), -3.01, 0.02);
}

}  // namespace
}  // namespace speechface::audio
