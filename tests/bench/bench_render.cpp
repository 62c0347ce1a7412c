// Render target (issue 5): frame time of the face offscreen at 1280×720
// (target: 60 fps even on Mesa's software renderer), as the live face renders
// on software GL (no antialiasing) and as offline rendering does (4×
// multisampling; antialiasing.h). Run under a display (./run.sh bench uses Xvfb
// when there is none). Baseline in the same process: finishing and reading back
// a 1280×720 frame with nothing drawn (one sample per pixel), the fixed cost of
// any offscreen frame.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "bench_ratio.h"
#include "render/face_renderer.h"
#include "render/fap_deformer.h"
#include "render/lip_faps.h"
#include "render/offscreen.h"
#include "test_paths.h"

namespace speechface::render {
namespace {

struct Setup {
  int width, height;
  std::unique_ptr<OffscreenContext> ctx;  // first: the renderer needs its context
  FaceModel face = make_default_face();
  std::unique_ptr<FaceRenderer> renderer;
  std::unique_ptr<FapDeformer> deformer;
  std::string error;
  Setup(int w, int h, Antialiasing aa) : width(w), height(h) {
    try {
      ctx = std::make_unique<OffscreenContext>(w, h, aa);
      renderer = std::make_unique<FaceRenderer>(face, test::assets_dir() / "shaders");
      deformer = std::make_unique<FapDeformer>(face);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
};

// One per (height, antialiasing); arg 1 of the benchmarks: 0 none (the live face on software
// GL), 1 4× multisampling (offline, and live on a GPU).
Setup& setup(int height = 720, int aa = 0) {
  static std::map<std::pair<int, int>, std::unique_ptr<Setup>> setups;
  auto& s = setups[{height, aa}];
  if (!s) {
    s = std::make_unique<Setup>(height * 16 / 9, height,
                                aa == 0 ? Antialiasing::kNone : Antialiasing::kMultisample4);
  }
  return *s;
}

const float kBg[3] = {0.2f, 0.2f, 0.25f};

void BM_FaceFrame_Deform_Draw_Readback(benchmark::State& state) {
  Setup& s = setup(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  if (!s.error.empty()) return state.SkipWithError(s.error.c_str());
  state.SetLabel(state.range(1) == 0 ? "no AA (live, software GL)" : "4x MSAA (offline)");
  std::vector<glm::vec3> p;
  FaceView v;
  v.width = s.width;
  v.height = s.height;
  int k = 0;
  for (auto _ : state) {
    const double t = k++ / 60.0;
    s.deformer->apply(lips_to_faps({2 * std::sin(6 * t), 6 + 6 * std::sin(9 * t),
                                    4 + 4 * std::sin(9 * t), 6 + 6 * std::sin(9 * t)},
                                   s.face.fapu),
                      p);
    s.renderer->update(p);
    s.ctx->begin();
    s.renderer->draw(v, kBg);
    benchmark::DoNotOptimize(s.ctx->finish().pixels.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FaceFrame_Deform_Draw_Readback)
    ->Args({720, 0})
    ->Args({720, 1})
    ->Args({360, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

void BM_FaceFrame_DeformOnly(benchmark::State& state) {
  Setup& s = setup();
  if (!s.error.empty()) return state.SkipWithError(s.error.c_str());
  std::vector<glm::vec3> p, n;
  int k = 0;
  for (auto _ : state) {
    const double t = k++ / 60.0;
    s.deformer->apply(lips_to_faps({0, 6 + 6 * std::sin(9 * t), 4, 6}, s.face.fapu), p);
    compute_normals(p, s.face.triangles, n);
    benchmark::DoNotOptimize(n.data());
  }
}
BENCHMARK(BM_FaceFrame_DeformOnly)->Unit(benchmark::kMillisecond);

void BM_Baseline_EmptyFrame_Readback(benchmark::State& state) {
  Setup& s = setup();
  if (!s.error.empty()) return state.SkipWithError(s.error.c_str());
  for (auto _ : state) {
    s.ctx->begin();
    benchmark::DoNotOptimize(s.ctx->finish().pixels.data());
  }
}
BENCHMARK(BM_Baseline_EmptyFrame_Readback)->Unit(benchmark::kMillisecond);

const bool kRatios = [] {
  bench::report_ratio("face frame, live (no AA) / empty frame",
                      "BM_FaceFrame_Deform_Draw_Readback/720/0/min_time:2.000",
                      "BM_Baseline_EmptyFrame_Readback", "face frame under 16.7 ms (60 fps)");
  bench::report_ratio("face frame, 4x MSAA / empty frame",
                      "BM_FaceFrame_Deform_Draw_Readback/720/1/min_time:2.000",
                      "BM_Baseline_EmptyFrame_Readback", "none (offline rendering)");
  return true;
}();

}  // namespace
}  // namespace speechface::render
