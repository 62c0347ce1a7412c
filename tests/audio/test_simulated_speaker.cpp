// The simulated speaker: the coarticulation model's known answers, and a
// timeline whose lips move as a real speaker's can, pauses and the wrap included.
#include <gtest/gtest.h>

#include <cmath>

#include "audio/coarticulation.h"
#include "audio/simulated_microphone.h"

namespace speechface::audio {
namespace {

TEST(Coarticulation, ALoneSegmentReachesItsTarget) {
  const std::vector<PhonemeEvent> one{{"a", 0.0, 0.2}};
  const Matrix v = coarticulate(one, {0.0, 0.1, 0.5});
  const ArticulatoryTarget open = articulatory_target("a");
  for (size_t k = 0; k < v.rows; ++k) {
    for (size_t p = 0; p < 4; ++p) EXPECT_FLOAT_EQ(v.at(k, p), open.target_mm[p]);
  }
}

TEST(Coarticulation, ADominantClosureBeatsItsNeighbours) {
  // /a p a/: at /p/'s centre the dominant closure (α 4 for v2) keeps the lips
  // nearly shut while the open vowels (α 1.2) pull at it; halfway between two
  // equal segments the value is their mean.
  const std::vector<PhonemeEvent> apa{{"a", 0.0, 0.1}, {"p", 0.1, 0.2}, {"a", 0.2, 0.3}};
  const Matrix v = coarticulate(apa, {0.15});
  const double open = articulatory_target("a").target_mm[1];
  const double closed = articulatory_target("p").target_mm[1];
  EXPECT_LT(v.at(0, 1) - closed, 0.35 * (open - closed));
  const std::vector<PhonemeEvent> ii{{"a", 0.0, 0.2}, {"a", 0.4, 0.6}};  // the same target twice
  EXPECT_FLOAT_EQ(coarticulate(ii, {0.3}).at(0, 1), static_cast<float>(open));
  const std::vector<PhonemeEvent> ap{{"@", 0.0, 0.2}, {"@", 0.4, 0.6}, {"_", 0.2, 0.4}};
  const Matrix mid = coarticulate(ap, {0.3});
  EXPECT_GT(mid.at(0, 1), 0.0f);  // the pause pulls the schwas' opening towards rest
  EXPECT_LT(mid.at(0, 1), articulatory_target("@").target_mm[1]);
}

TEST(Coarticulation, SegmentsInAnyOrderGiveTheSameLips) {
  const std::vector<PhonemeEvent> ph{{"m", 0.0, 0.1}, {"a", 0.1, 0.25}, {"s", 0.25, 0.4}};
  std::vector<ArticulatorySegment> seg = articulatory_segments(ph, {0.1, 3});
  const std::vector<double> t{0.05, 0.2, 0.33};
  const Matrix a = coarticulate(seg, t);
  std::swap(seg[0], seg[2]);
  const Matrix b = coarticulate(seg, t);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(coarticulate(ph, t, {0.1, 3}).values, a.values);  // the phoneme form is the same
}

class Timeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    timeline_ = new SpeakerTimeline(
        {"Put the butcher block table in the garage.", "Where were you while we were away?"}, 0.8,
        1, 2);
  }
  static void TearDownTestSuite() { delete timeline_; }
  static SpeakerTimeline* timeline_;
};
SpeakerTimeline* Timeline::timeline_ = nullptr;

TEST_F(Timeline, LipsNeverMoveFasterThanARealSpeakers) {
  // Lips move at up to about 250 mm/s in fast speech: at most ~4 mm between
  // two video frames. The virtual cameras' tracker is sized for that (§3.2);
  // a jump where a sentence starts or the timeline wraps would break it.
  const SpeakerTimeline& tl = *timeline_;
  const double length_s = static_cast<double>(tl.length_samples()) / tl.sample_rate_hz();
  double worst = 0, worst_t = 0;
  auto prev = tl.lips_at(-1.0 / 60);
  for (double t = 0; t < length_s + 0.5; t += 1.0 / 60) {
    const auto now = tl.lips_at(t);
    for (size_t p = 0; p < 4; ++p) {
      if (std::abs(now[p] - prev[p]) > worst) {
        worst = std::abs(now[p] - prev[p]);
        worst_t = t;
      }
    }
    prev = now;
  }
  EXPECT_LT(worst, 4.0) << "a jump of " << worst << " mm at " << worst_t << " s";
  EXPECT_GT(worst, 0.5);  // and they do move
}

TEST_F(Timeline, PausesAreSilentWithTheFaceAtRest) {
  const SpeakerTimeline& tl = *timeline_;
  for (const auto& s : tl.sentences()) {
    const int64_t mid = s.first_sample - 12800 / 2;  // the middle of the 0.8 s pause before it
    int16_t x[64];
    tl.samples(mid, 64, x);
    for (int16_t v : x) EXPECT_EQ(v, 0);
    const auto l = tl.lips_at(static_cast<double>(mid) / 16000);
    for (double v : l) EXPECT_LT(std::abs(v), 0.5) << s.text;
    EXPECT_EQ(tl.sentence_at(static_cast<double>(mid) / 16000), "");
    EXPECT_EQ(tl.sentence_at(static_cast<double>(s.first_sample + 800) / 16000), s.text);
  }
  EXPECT_EQ(tl.sentences().size(), 4u);  // two sentences, twice round
  // A take recorded from the start begins with the face at rest: its neutral.
  for (double t = 0; t < 0.5; t += 1.0 / 60) {
    for (double v : tl.lips_at(t)) EXPECT_LT(std::abs(v), 0.3) << t << " s";
  }
}

TEST_F(Timeline, EachSayingIsDifferentAndTheTimelineRepeats) {
  const SpeakerTimeline& tl = *timeline_;
  const auto& s = tl.sentences();
  EXPECT_EQ(s[0].text, s[2].text);
  EXPECT_NE(s[0].take.audio.size(), s[2].take.audio.size());  // another rate
  const double length_s = static_cast<double>(tl.length_samples()) / 16000;
  for (double t : {0.3, 1.5, 2.7}) {
    const auto a = tl.lips_at(t), b = tl.lips_at(t + length_s);
    for (size_t p = 0; p < 4; ++p) EXPECT_NEAR(a[p], b[p], 1e-9);
  }
  int16_t x[16], y[16];
  tl.samples(20000, 16, x);
  tl.samples(20000 + tl.length_samples(), 16, y);
  EXPECT_TRUE(std::equal(x, x + 16, y));
}

}  // namespace
}  // namespace speechface::audio
