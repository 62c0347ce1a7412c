// Audio targets (issue 2):
//   features (resampling, PCBF, F0, energy) at least 500 × real time on one core;
//   a query into a 2 k-row table (the paper's size) under 50 µs;
//   at 1 M rows, the kd-tree index at least 20 × faster than brute force with
//   recall@1 of at least 0.95, all three measured side by side in one run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "audio/features.h"
#include "audio/neighbour_index.h"
#include "audio/sound_file.h"
#include "bench_ratio.h"

namespace speechface::audio {
namespace {

// 10 s of a voiced, vowel-like signal at 44.1 kHz (a sound card's rate).
std::vector<float> test_signal(int rate, double seconds) {
  std::vector<float> x(static_cast<size_t>(rate * seconds));
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / rate;
    const double f0 = 120 + 30 * std::sin(2 * std::numbers::pi * 0.5 * t);
    double s = 0;
    for (int h = 1; h <= 20; ++h) s += std::sin(2 * std::numbers::pi * h * f0 * t) / h;
    x[i] = static_cast<float>(0.1 * s) + noise(rng);
  }
  return x;
}

void BM_Features_44k1_to_PCBF(benchmark::State& state) {
  const std::vector<float> x = test_signal(44100, 10.0);
  FeatureExtractor fx;
  for (auto _ : state) {
    const std::vector<float> y = resample(x, 44100, 16000);
    BlockFeatures f = fx.compute(y);
    benchmark::DoNotOptimize(f.values.values.data());
  }
  state.counters["x_realtime"] = benchmark::Counter(10.0 * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Features_44k1_to_PCBF)->Unit(benchmark::kMillisecond);

// Baseline: the resampling alone (libsoxr), the part every file goes through.
void BM_Baseline_ResampleOnly(benchmark::State& state) {
  const std::vector<float> x = test_signal(44100, 10.0);
  for (auto _ : state) {
    const std::vector<float> y = resample(x, 44100, 16000);
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_Baseline_ResampleOnly)->Unit(benchmark::kMillisecond);

// Speech-like table: features of real speech have a low intrinsic dimension
// (a few articulators drive them). Rows are x = W z + e, z a smooth 12-d random
// walk, e small noise, in 93 dimensions (the paper's stacked vector).
constexpr int kLatent = 12;

Matrix speech_like_rows(size_t rows, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n;
  static const std::vector<float> w = [] {
    std::mt19937 r(99);
    std::normal_distribution<float> g;
    std::vector<float> m(93 * kLatent);
    for (auto& v : m) v = g(r);
    return m;
  }();
  Matrix out(rows, 93);
  float z[kLatent] = {0};
  for (size_t r = 0; r < rows; ++r) {
    for (float& v : z) v = 0.97f * v + 0.25f * n(rng);
    for (size_t c = 0; c < 93; ++c) {
      float s = 0;
      for (int j = 0; j < kLatent; ++j) s += w[c * kLatent + static_cast<size_t>(j)] * z[j];
      out.at(r, c) = s + 0.1f * n(rng);
    }
  }
  return out;
}

void BM_Query_2k_Exact(benchmark::State& state) {
  const Matrix table = speech_like_rows(2000, 1);
  const Matrix queries = speech_like_rows(256, 2);
  const NeighbourIndex index(table, {IndexKind::kExact});
  size_t i = 0, idx;
  float d;
  for (auto _ : state) {
    index.search(queries.row(i++ % queries.rows), 1, &idx, &d);
    benchmark::DoNotOptimize(idx);
  }
}
BENCHMARK(BM_Query_2k_Exact)->Unit(benchmark::kMicrosecond);

// The baseline for a 2 k query: the plainest brute force, a loop over rows.
void BM_Baseline_Query_2k_PlainLoop(benchmark::State& state) {
  const Matrix table = speech_like_rows(2000, 1);
  const Matrix queries = speech_like_rows(256, 2);
  size_t i = 0;
  for (auto _ : state) {
    const float* q = queries.row(i++ % queries.rows);
    size_t best = 0;
    float best_d = 1e30f;
    for (size_t r = 0; r < table.rows; ++r) {
      const float* t = table.row(r);
      float s = 0;
      for (size_t c = 0; c < 93; ++c) s += (t[c] - q[c]) * (t[c] - q[c]);
      if (s < best_d) best_d = s, best = r;
    }
    benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(BM_Baseline_Query_2k_PlainLoop)->Unit(benchmark::kMicrosecond);

struct MillionRows {
  Matrix table = speech_like_rows(1000000, 3);
  Matrix queries = speech_like_rows(200, 4);
  NeighbourIndex exact{table, {IndexKind::kExact}};
  NeighbourIndex kdtree{table, {IndexKind::kKdTree}};
  std::vector<size_t> truth;
  MillionRows() {
    truth.resize(queries.rows);
    float d;
    for (size_t q = 0; q < queries.rows; ++q) exact.search(queries.row(q), 1, &truth[q], &d);
  }
};

MillionRows& million() {
  static MillionRows m;
  return m;
}

void BM_Query_1M_BruteForce(benchmark::State& state) {
  MillionRows& m = million();
  size_t i = 0, idx;
  float d;
  for (auto _ : state) {
    m.exact.search(m.queries.row(i++ % m.queries.rows), 1, &idx, &d);
    benchmark::DoNotOptimize(idx);
  }
}
BENCHMARK(BM_Query_1M_BruteForce)->Unit(benchmark::kMicrosecond)->Iterations(100);

void BM_Query_1M_KdTree(benchmark::State& state) {
  MillionRows& m = million();
  size_t i = 0, idx, hits = 0, n = 0;
  float d;
  for (auto _ : state) {
    const size_t q = i++ % m.queries.rows;
    m.kdtree.search(m.queries.row(q), 1, &idx, &d);
    hits += idx == m.truth[q];
    ++n;
  }
  state.counters["recall_at_1"] = static_cast<double>(hits) / static_cast<double>(n);
}
BENCHMARK(BM_Query_1M_KdTree)->Unit(benchmark::kMicrosecond)->Iterations(2000);

const bool kRatios = [] {
  bench::report_ratio("resample + features / resample alone", "BM_Features_44k1_to_PCBF",
                      "BM_Baseline_ResampleOnly", "x_realtime >= 500 (10 s of audio per run)");
  bench::report_ratio("2k query, FLANN exact / plain loop", "BM_Query_2k_Exact",
                      "BM_Baseline_Query_2k_PlainLoop", "query under 50 us");
  bench::report_ratio("1M query, kd-tree / brute force", "BM_Query_1M_KdTree/iterations:2000",
                      "BM_Query_1M_BruteForce/iterations:100", "<= 0.05 (20x), recall >= 0.95");
  return true;
}();

}  // namespace
}  // namespace speechface::audio
