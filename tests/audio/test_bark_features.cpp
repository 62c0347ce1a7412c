#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "audio/bark_filterbank.h"
#include "audio/features.h"
#include "audio/lpc.h"

namespace speechface::audio {
namespace {

std::vector<float> tone(double f, size_t n, double amp = 0.5, int rate = 16000) {
  std::vector<float> x(n);
  for (size_t i = 0; i < n; ++i)
    x[i] = static_cast<float>(amp * std::sin(2 * std::numbers::pi * f * i / rate));
  return x;
}

TEST(Bark, ScaleMatchesHermansky) {
  // z = 6 asinh(f/600): 600 Hz is 5.29 Bark, 8 kHz is 19.70 Bark.
  EXPECT_NEAR(hz_to_bark(600.0), 6.0 * std::asinh(1.0), 1e-12);
  EXPECT_NEAR(hz_to_bark(8000.0), 19.70, 0.01);
  EXPECT_NEAR(bark_to_hz(hz_to_bark(1234.0)), 1234.0, 1e-9);
}

TEST(Bark, MaskingCurveShape) {
  EXPECT_EQ(critical_band_weight(0.0), 1.0);
  EXPECT_EQ(critical_band_weight(0.5), 1.0);
  EXPECT_NEAR(critical_band_weight(-1.5), 0.1, 1e-12);                  // 10 dB/Bark below
  EXPECT_NEAR(critical_band_weight(0.9), std::pow(10.0, -1.0), 1e-12);  // 25 dB/Bark above
  EXPECT_EQ(critical_band_weight(-2.6), 0.0);
  EXPECT_EQ(critical_band_weight(1.31), 0.0);
}

TEST(Bark, TwentyNineBandsSpanTheBand) {
  const BarkFilterbank fb;
  ASSERT_EQ(fb.num_bands(), 29u);
  EXPECT_NEAR(hz_to_bark(fb.center_hz(0)), hz_to_bark(8000) / 30, 1e-9);
  EXPECT_NEAR(hz_to_bark(fb.center_hz(28)), 29 * hz_to_bark(8000) / 30, 1e-9);
  for (size_t b = 1; b < fb.num_bands(); ++b) EXPECT_GT(fb.center_hz(b), fb.center_hz(b - 1));
}

class ToneLandsInItsBand : public ::testing::TestWithParam<double> {};

TEST_P(ToneLandsInItsBand, StrongestBandHoldsTheFrequency) {
  const double f = GetParam();
  FeatureExtractor fx;
  const auto x = tone(f, 16000);
  const BlockFeatures feats = fx.compute(x);
  ASSERT_EQ(feats.values.cols, 31u);
  const float* row = feats.values.row(30);
  const auto strongest = static_cast<size_t>(std::max_element(row, row + 29) - row);
  const BarkFilterbank fb;
  // The strongest band's flat top (±0.5 Bark) holds the tone.
  EXPECT_LE(std::abs(hz_to_bark(fb.center_hz(strongest)) - hz_to_bark(f)), 0.5 + 1e-6)
      << "tone " << f << " Hz, strongest band centre " << fb.center_hz(strongest) << " Hz";
  // Bands more than 3 Bark away are at least 30 dB down.
  for (size_t b = 0; b < 29; ++b) {
    if (std::abs(hz_to_bark(fb.center_hz(b)) - hz_to_bark(f)) > 3.0) {
      EXPECT_LT(row[b], row[strongest] - 30.0f) << "band " << b;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tones, ToneLandsInItsBand,
                         ::testing::Values(250.0, 500.0, 1000.0, 2000.0, 3500.0, 6000.0));

TEST(Features, NamesAndDimensions) {
  FeatureOptions pcbf;
  EXPECT_EQ(pcbf.dims(), 31u);  // §3.1: 29 PCBF + F0 + energy
  const auto names = pcbf.names();
  EXPECT_EQ(names.front(), "cb01");
  EXPECT_EQ(names[28], "cb29");
  EXPECT_EQ(names[29], "f0_hz");
  EXPECT_EQ(names[30], "energy_db");
  FeatureOptions lpc;
  lpc.kind = FeatureKind::kLpc;
  EXPECT_EQ(lpc.dims(), 18u);
  EXPECT_EQ(lpc.names().front(), "lpc01");
}

TEST(Features, EnergyOfAFullScaleTone) {
  FeatureExtractor fx;
  // 4 kHz: four samples a period, so a 267-sample block holds whole periods
  // but for three samples, and the mean square is 1/2 within 0.4 %.
  const BlockFeatures f = fx.compute(tone(4000.0, 8000, 1.0));
  ASSERT_EQ(f.values.rows, 30u);
  EXPECT_NEAR(f.values.at(10, 30), -3.01f, 0.02f);  // −3.01 dBFS
  const BlockFeatures quiet = fx.compute(tone(4000.0, 8000, 0.01));
  EXPECT_NEAR(quiet.values.at(10, 30), -43.01f, 0.02f);  // 40 dB down
}

TEST(Features, F0OfAToneInTheVector) {
  FeatureExtractor fx;
  const BlockFeatures f = fx.compute(tone(200.0, 8000, 0.5));
  EXPECT_NEAR(f.values.at(10, 29), 200.0f, 4.0f);
  EXPECT_EQ(f.voicing[10], Voicing::kPeriodic);
}

TEST(Features, PreEmphasisTiltsTheSpectrum) {
  // The same two tones, with and without pre-emphasis: 0.97 removes more of the low tone.
  auto x = tone(150.0, 4000);
  const auto hi = tone(4000.0, 4000);
  for (size_t i = 0; i < x.size(); ++i) x[i] += hi[i];
  FeatureOptions with;
  FeatureOptions without;
  without.pre_emphasis = 0.0;
  FeatureExtractor a(with), b(without);
  const auto fa = a.compute(x).values, fb = b.compute(x).values;
  const BarkFilterbank bank;
  size_t low_band = 0, high_band = 0;
  for (size_t i = 0; i < 29; ++i) {
    if (std::abs(bank.center_hz(i) - 150) < std::abs(bank.center_hz(low_band) - 150)) low_band = i;
    if (std::abs(bank.center_hz(i) - 4000) < std::abs(bank.center_hz(high_band) - 4000))
      high_band = i;
  }
  const float tilt_with = fa.at(5, high_band) - fa.at(5, low_band);
  const float tilt_without = fb.at(5, high_band) - fb.at(5, low_band);
  // |1 − 0.97 e^{−jω}|² is −23.7 dB at 150 Hz and +2.9 dB at 4 kHz: 26.6 dB of tilt.
  EXPECT_NEAR(tilt_with - tilt_without, 26.0f, 3.0f);
}

TEST(Features, OutsideTheSignalCountsAsZero) {
  FeatureExtractor fx;
  const auto x = tone(300.0, 1600);
  const BlockFeatures whole = fx.compute(x);
  // A view of the middle of the signal gives the same block as the whole signal,
  // as long as the view holds the block's history and look-ahead.
  const int64_t k = 3;
  const int64_t from = fx.grid().begin(k) - fx.history_samples();
  const int64_t to = fx.grid().end(k) + fx.lookahead_samples();
  const SignalView part{x.data() + from, from, to - from};
  std::vector<float> out(fx.dims());
  fx.compute_block(part, k, out.data());
  for (size_t c = 0; c < fx.dims(); ++c) EXPECT_FLOAT_EQ(out[c], whole.values.at(3, c)) << c;
}

// By default a block's features end with the block: what comes after it
// changes nothing in it, and the extractor says it needs no look-ahead. The
// centred F0 window (an option) sees the future.
TEST(Features, TheTrailingPitchWindowNeedsNothingAfterTheBlock) {
  FeatureOptions centred_options;
  centred_options.pitch_window = PitchWindow::kCentred;
  FeatureExtractor trailing{FeatureOptions{}}, centred(centred_options);
  EXPECT_EQ(trailing.lookahead_samples(), 0);
  EXPECT_EQ(centred.lookahead_samples(), 400 - 133);  // half the 50 ms window past the centre
  auto x = tone(180.0, 3200);
  const int64_t k = 6;
  const int64_t end = trailing.grid().end(k);
  std::vector<float> before(trailing.dims()), after(trailing.dims());
  std::vector<float> centred_before(centred.dims()), centred_after(centred.dims());
  const SignalView view{x.data(), 0, static_cast<int64_t>(x.size())};
  trailing.compute_block(view, k, before.data());
  centred.compute_block(view, k, centred_before.data());
  for (size_t i = static_cast<size_t>(end); i < x.size(); ++i) x[i] = 0.0f;  // the future goes
  trailing.compute_block(view, k, after.data());
  centred.compute_block(view, k, centred_after.data());
  for (size_t c = 0; c < trailing.dims(); ++c) EXPECT_EQ(before[c], after[c]) << c;
  EXPECT_NEAR(before[29], 180.0f, 4.0f);             // F0 of the 50 ms before the block's end
  EXPECT_NE(centred_before[29], centred_after[29]);  // the centred window saw the future
}

TEST(Lpc, RecoversAnAutoregressiveProcess) {
  // x(n) = 1.3 x(n−1) − 0.6 x(n−2) + e(n)
  std::mt19937 rng(1);
  std::normal_distribution<double> e(0.0, 1.0);
  std::vector<float> x(20000);
  double x1 = 0, x2 = 0;
  for (auto& v : x) {
    const double y = 1.3 * x1 - 0.6 * x2 + e(rng);
    v = static_cast<float>(y);
    x2 = x1;
    x1 = y;
  }
  double r[3], a[2];
  autocorrelation(x.data(), x.size(), 2, r);
  levinson_durbin(r, 2, a);
  EXPECT_NEAR(a[0], 1.3, 0.03);
  EXPECT_NEAR(a[1], -0.6, 0.03);
}

TEST(Lpc, SilentBlockGivesZeros) {
  const double r[4] = {0, 0, 0, 0};
  double a[3] = {9, 9, 9};
  EXPECT_EQ(levinson_durbin(r, 3, a), 0.0);
  EXPECT_EQ(a[0], 0.0);
  EXPECT_EQ(a[2], 0.0);
}

TEST(Features, RejectsUnknownKinds) {
  EXPECT_THROW(parse_feature_kind("mfcc"), std::invalid_argument);
  EXPECT_EQ(parse_feature_kind("lpc"), FeatureKind::kLpc);
}

}  // namespace
}  // namespace speechface::audio
