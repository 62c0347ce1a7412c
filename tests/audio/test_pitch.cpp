#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "audio/pitch.h"

namespace speechface::audio {
namespace {

std::vector<float> tone(double f0, size_t n, double amp = 0.3, int rate = 16000) {
  std::vector<float> x(n);
  for (size_t i = 0; i < n; ++i)
    x[i] = static_cast<float>(amp * std::sin(2 * std::numbers::pi * f0 * i / rate + 0.3));
  return x;
}

// Glottal-like pulse train: one decaying pulse per period, each starting on the
// sample at or before its exact time, so a fractional period jitters by up to
// one sample (2.8 % at 450 Hz), as sampled voices do.
std::vector<float> pulse_train(double f0, size_t n, int rate = 16000) {
  std::vector<float> x(n, 0.0f);
  const double period = rate / f0;
  for (double t0 = 3.0; t0 < static_cast<double>(n); t0 += period) {
    for (int j = 0; j < 60; ++j) {
      const auto i = static_cast<size_t>(t0) + static_cast<size_t>(j);
      // A 700 Hz first-formant ringing, as a vowel's impulse response.
      if (i < n) x[i] += static_cast<float>(0.5 * std::exp(-j / 12.0) * std::cos(j * 0.275));
    }
  }
  return x;
}

class PitchOfKnownSignals : public ::testing::TestWithParam<double> {};

TEST_P(PitchOfKnownSignals, ToneWithinTwoPercent) {
  PitchTracker tracker;
  const double f0 = GetParam();
  const auto x = tone(f0, tracker.window_samples());
  const PitchEstimate e = tracker.analyse(x.data());
  EXPECT_EQ(e.voicing, Voicing::kPeriodic);
  EXPECT_NEAR(e.f0_hz, f0, 0.02 * f0);
}

TEST_P(PitchOfKnownSignals, PulseTrainWithinTwoPercent) {
  PitchTracker tracker;
  const double f0 = GetParam();
  const auto x = pulse_train(f0, tracker.window_samples());
  const PitchEstimate e = tracker.analyse(x.data());
  EXPECT_EQ(e.voicing, Voicing::kPeriodic);
  EXPECT_NEAR(e.f0_hz, f0, 0.02 * f0) << "strength " << e.strength;
}

TEST_P(PitchOfKnownSignals, BandLimitedPulseTrainWithinTwoPercent) {
  // All harmonics of f0 up to 4 kHz at equal amplitude: exactly periodic.
  PitchTracker tracker;
  const double f0 = GetParam();
  std::vector<float> x(tracker.window_samples(), 0.0f);
  for (int h = 1; h * f0 < 4000.0; ++h) {
    for (size_t i = 0; i < x.size(); ++i) {
      x[i] += static_cast<float>(0.05 * std::cos(2 * std::numbers::pi * h * f0 * i / 16000.0));
    }
  }
  const PitchEstimate e = tracker.analyse(x.data());
  EXPECT_EQ(e.voicing, Voicing::kPeriodic);
  EXPECT_NEAR(e.f0_hz, f0, 0.02 * f0) << "strength " << e.strength;
}

INSTANTIATE_TEST_SUITE_P(F0, PitchOfKnownSignals,
                         ::testing::Values(70.0, 100.0, 133.3, 180.0, 220.0, 310.0, 450.0));

TEST(Pitch, WhiteNoiseIsAperiodic) {
  PitchTracker tracker;
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0.0f, 0.2f);
  int aperiodic = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<float> x(tracker.window_samples());
    for (auto& v : x) v = n(rng);
    const PitchEstimate e = tracker.analyse(x.data());
    if (e.voicing == Voicing::kAperiodic) {
      ++aperiodic;
      EXPECT_EQ(e.f0_hz, 0.0);
    }
  }
  EXPECT_EQ(aperiodic, 20);
}

TEST(Pitch, SilenceIsAperiodic) {
  PitchTracker tracker;
  std::vector<float> x(tracker.window_samples(), 0.0f);
  EXPECT_EQ(tracker.analyse(x.data()).voicing, Voicing::kAperiodic);
  x = tone(200, x.size(), 1e-5);  // −100 dBFS
  EXPECT_EQ(tracker.analyse(x.data()).voicing, Voicing::kAperiodic);
}

TEST(Pitch, ToneInNoiseIsMixed) {
  PitchTracker tracker;
  std::mt19937 rng(5);
  std::normal_distribution<float> n(0.0f, 0.2f);
  auto x = tone(150, tracker.window_samples(), 0.3);
  for (auto& v : x) v += n(rng);  // SNR 0.5 dB: voiced-fricative territory
  const PitchEstimate e = tracker.analyse(x.data());
  EXPECT_EQ(e.voicing, Voicing::kMixed) << "strength " << e.strength;
  EXPECT_NEAR(e.f0_hz, 150.0, 0.03 * 150.0);
}

TEST(Pitch, WindowIsThreeBlocks) {
  EXPECT_EQ(PitchTracker().window_samples(), 800u);  // 50 ms at 16 kHz
}

TEST(Pitch, RejectsBadOptions) {
  PitchOptions o;
  o.min_f0_hz = 20;  // two periods need 100 ms, more than the 50 ms window
  EXPECT_THROW(PitchTracker{o}, std::invalid_argument);
  o = {};
  o.max_f0_hz = o.min_f0_hz;
  EXPECT_THROW(PitchTracker{o}, std::invalid_argument);
}

}  // namespace
}  // namespace speechface::audio
