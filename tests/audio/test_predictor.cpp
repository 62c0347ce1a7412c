#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "audio/delay_line.h"
#include "audio/metrics.h"
#include "audio/model.h"
#include "audio/neighbour_index.h"
#include "audio/normalizer.h"
#include "audio/smoothing.h"

namespace speechface::audio {
namespace {

Matrix ramp(size_t rows, size_t cols) {
  Matrix m(rows, cols);
  for (size_t r = 0; r < rows; ++r)
    for (size_t c = 0; c < cols; ++c) m.at(r, c) = static_cast<float>(100 * r + c);
  return m;
}

TEST(DelayLine, PaperTapsAreMinusFiveZeroPlusFive) {
  const ContextOptions paper;  // §3.3
  EXPECT_EQ(paper.offsets(), (std::vector<int>{-5, 0, 5}));
  ContextOptions fine{5, 1, false};
  EXPECT_EQ(fine.offsets().size(), 11u);
  ContextOptions none{0, 1, false};
  EXPECT_EQ(none.offsets(), std::vector<int>{0});
  ContextOptions causal{5, 5, true};
  EXPECT_EQ(causal.offsets(), (std::vector<int>{-10, -5, 0}));
  EXPECT_EQ(causal.lookahead_frames(), 0);
  EXPECT_EQ(paper.lookahead_frames(), 5);
  EXPECT_THROW((ContextOptions{5, 2, false}.offsets()), std::invalid_argument);
}

TEST(DelayLine, StacksToNinetyThreeAndClampsAtTheEdges) {
  const Matrix frames = ramp(20, 31);
  const Matrix s = stack_context(frames, ContextOptions{});
  ASSERT_EQ(s.cols, 93u);  // §3.3: [a(k−5), a(k), a(k+5)]
  ASSERT_EQ(s.rows, 20u);
  // Frame 10: taps 5, 10, 15.
  EXPECT_EQ(s.at(10, 0), frames.at(5, 0));
  EXPECT_EQ(s.at(10, 31), frames.at(10, 0));
  EXPECT_EQ(s.at(10, 62 + 30), frames.at(15, 30));
  // Frame 2: k−5 clamps to frame 0; frame 18: k+5 clamps to frame 19.
  EXPECT_EQ(s.at(2, 0), frames.at(0, 0));
  EXPECT_EQ(s.at(18, 62), frames.at(19, 0));
}

TEST(Normalizer, ZScoresWithTrainingStatistics) {
  Matrix m(4, 2);
  const float col0[] = {1, 2, 3, 4}, col1[] = {100, 300, 100, 300};
  for (size_t r = 0; r < 4; ++r) {
    m.at(r, 0) = col0[r];
    m.at(r, 1) = col1[r];
  }
  const Normalizer n = Normalizer::fit(m);
  EXPECT_FLOAT_EQ(n.mean[0], 2.5f);
  EXPECT_FLOAT_EQ(n.mean[1], 200.0f);
  EXPECT_FLOAT_EQ(n.scale[1], 0.01f);
  Matrix x = m;
  n.apply(x);
  EXPECT_FLOAT_EQ(x.at(0, 1), -1.0f);
  EXPECT_FLOAT_EQ(x.at(1, 1), 1.0f);
  Matrix constant(3, 1, 5.0f);
  EXPECT_FLOAT_EQ(Normalizer::fit(constant).scale[0], 1.0f);
}

TEST(Metrics, KnownAnswers) {
  const std::vector<float> truth{1, 2, 3, 4, 5};
  EXPECT_NEAR(normalised_mse(truth, truth), 0.0, 1e-12);
  EXPECT_NEAR(correlation(truth, truth), 1.0, 1e-12);
  const std::vector<float> mirrored{5, 4, 3, 2, 1};
  EXPECT_NEAR(correlation(mirrored, truth), -1.0, 1e-12);
  // (v̂ − v)² = 16, 4, 0, 4, 16 → mean 8; σ_v² = 2 → ε = 4.
  EXPECT_NEAR(normalised_mse(mirrored, truth), 4.0, 1e-12);
  const std::vector<float> mean(5, 3.0f);
  EXPECT_NEAR(normalised_mse(mean, truth), 1.0, 1e-12);  // predicting the mean: ε = 1
  EXPECT_TRUE(std::isnan(correlation(mean, truth)));     // ρ undefined, not invented
  const std::vector<float> scaled{2, 4, 6, 8, 10};
  EXPECT_NEAR(correlation(scaled, truth), 1.0, 1e-12);  // ρ ignores scale, ε does not
  EXPECT_NEAR(normalised_mse(scaled, truth), 11.0 / 2.0, 1e-12);
}

TEST(Smoothing, FiftyMillisecondsIsThreeFrames) {
  EXPECT_EQ(smoothing_window_frames(50.0, 60), 3);  // §4
  EXPECT_EQ(smoothing_window_frames(0.0, 60), 1);
  EXPECT_EQ(smoothing_window_frames(100.0, 60), 7);
  Matrix m(5, 1);
  const float v[] = {0, 3, 0, 3, 0};
  for (size_t r = 0; r < 5; ++r) m.at(r, 0) = v[r];
  const Matrix s = mean_filter(m, 3);
  EXPECT_FLOAT_EQ(s.at(0, 0), 1.5f);  // edge: mean of frames 0, 1
  EXPECT_FLOAT_EQ(s.at(1, 0), 1.0f);
  EXPECT_FLOAT_EQ(s.at(2, 0), 2.0f);
  EXPECT_FLOAT_EQ(s.at(4, 0), 1.5f);
  // Trailing (a causal model's): frames k−2, k−1, k.
  const Matrix t = mean_filter(m, 3, true);
  EXPECT_FLOAT_EQ(t.at(0, 0), 0.0f);  // edge: frame 0 alone
  EXPECT_FLOAT_EQ(t.at(1, 0), 1.5f);
  EXPECT_FLOAT_EQ(t.at(2, 0), 1.0f);
  EXPECT_FLOAT_EQ(t.at(3, 0), 2.0f);
  EXPECT_FLOAT_EQ(t.at(4, 0), 1.0f);
}

TEST(NeighbourIndex, ExactMatchesBruteForce) {
  std::mt19937 rng(2);
  std::normal_distribution<float> n;
  Matrix table(500, 93), queries(50, 93);
  for (auto& v : table.values) v = n(rng);
  for (auto& v : queries.values) v = n(rng);
  const NeighbourIndex index(table, {IndexKind::kExact});
  EXPECT_EQ(index.kind(), IndexKind::kExact);
  for (size_t q = 0; q < queries.rows; ++q) {
    size_t best = 0;
    double best_d = 1e300;
    for (size_t r = 0; r < table.rows; ++r) {
      double d = 0;
      for (size_t c = 0; c < 93; ++c) d += std::pow(table.at(r, c) - queries.at(q, c), 2);
      if (d < best_d) {
        best_d = d;
        best = r;
      }
    }
    size_t idx;
    float dist;
    index.search(queries.row(q), 1, &idx, &dist);
    EXPECT_EQ(idx, best);
    EXPECT_NEAR(dist, best_d, 1e-3 * best_d);
  }
}

TEST(NeighbourIndex, AutoChoosesBySize) {
  Matrix small(10, 3, 1.0f);
  EXPECT_EQ(NeighbourIndex(small, {}).kind(), IndexKind::kExact);
  IndexOptions o;
  o.auto_exact_max_rows = 5;
  EXPECT_EQ(NeighbourIndex(small, o).kind(), IndexKind::kKdTree);
  EXPECT_THROW(NeighbourIndex(Matrix(), {}), std::invalid_argument);
}

TEST(Predictor, NearestNeighbourReturnsTheTrainingTarget) {
  // Two takes whose frames are distinct points; predicting a training take
  // with k = 1, no context and no smoothing gives its targets back exactly.
  TrainingTake a{ramp(30, 4), Matrix(30, 2)};
  for (size_t r = 0; r < 30; ++r)
    a.targets.at(r, 0) = static_cast<float>(r), a.targets.at(r, 1) = 1;
  ModelSettings s;
  s.context = {0, 1, false};
  s.smooth_ms = 0;
  const std::vector<TrainingTake> takes{a};
  const std::vector<std::string> fnames{"a", "b", "c", "d"};
  // The names' count must match the features' width.
  Predictor p(train_model(takes, s, fnames, {"v1", "v2"}));
  const Matrix out = p.predict(a.features);
  for (size_t r = 0; r < 30; ++r) EXPECT_FLOAT_EQ(out.at(r, 0), static_cast<float>(r));
  // k = 2 averages the two nearest rows: for frame 10 those are 10 and 9 or 11.
  s.k = 2;
  Predictor p2(train_model(takes, s, fnames, {"v1", "v2"}));
  const Matrix out2 = p2.predict(a.features);
  EXPECT_TRUE(out2.at(10, 0) == 9.5f || out2.at(10, 0) == 10.5f) << out2.at(10, 0);
}

TEST(Predictor, RejectsMismatchedShapes) {
  ModelSettings s;
  TrainingTake t{Matrix(10, 3), Matrix(9, 1)};
  const std::vector<TrainingTake> takes{t};
  EXPECT_THROW(train_model(takes, s, {"a", "b", "c"}, {"v"}), std::invalid_argument);
  EXPECT_THROW(train_model({}, s, {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace speechface::audio
