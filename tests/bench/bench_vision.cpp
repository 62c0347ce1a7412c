// Vision target (issue 4): tracking 27 markers in two 648×484 views and
// triangulating them, per frame, against the 16.7 ms frame budget (target:
// under 3 ms on one core). Baseline in the same process: turning the two
// frames into grey images, the least any tracker does per frame.
#include <benchmark/benchmark.h>

#include <cstring>

#include "bench_ratio.h"
#include "test_paths.h"
#include "vision/face_reconstruction.h"
#include "vision/marker_suggestion.h"
#include "vision/marker_tracker.h"
#include "vision/virtual_rig.h"

namespace speechface::vision {
namespace {

struct Scene {
  VirtualRig rig{MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv")};
  std::vector<capture::Image> frames[2];
  std::vector<Vec2> start[2];
  Scene() {
    for (int k = 0; k < 60; ++k) {
      RigState s;
      s.t_s = k / 60.0;
      s.lips_mm = {3 * std::sin(k * 0.2), 6 + 6 * std::sin(k * 0.15), 3,
                   4 + 4 * std::sin(k * 0.15)};
      for (int c = 0; c < 2; ++c) {
        frames[c].push_back(rig.render(c, s, static_cast<uint64_t>(k)));
        if (k == 0) start[c] = rig.marker_pixels(c, s);
      }
    }
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

void BM_TrackAndTriangulate27Markers(benchmark::State& state) {
  Scene& s = scene();
  MarkerTracker t[2] = {MarkerTracker(27), MarkerTracker(27)};
  for (int c = 0; c < 2; ++c)
    for (size_t i = 0; i < 27; ++i) t[c].place(i, s.start[c][i], s.frames[c][0]);
  FaceReconstructor recon(s.rig.markers(), s.rig.calibration());
  size_t k = 1;
  for (auto _ : state) {
    if (k == s.frames[0].size()) {  // loop the clip from its start
      k = 1;
      for (int c = 0; c < 2; ++c)
        for (size_t i = 0; i < 27; ++i) t[c].place(i, s.start[c][i], s.frames[c][0]);
    }
    t[0].track(s.frames[0][k]);
    t[1].track(s.frames[1][k]);
    ReconstructedFrame f = recon.add(t[0].observations(), t[1].observations());
    benchmark::DoNotOptimize(f.markers_in_cam.data());
    ++k;
  }
  state.counters["budget_share_of_16.7ms"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 0.0166667,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrackAndTriangulate27Markers)->Unit(benchmark::kMillisecond);

void BM_Baseline_TwoFramesToGrey(benchmark::State& state) {
  Scene& s = scene();
  std::vector<uint8_t> grey(648 * 484);
  size_t k = 0;
  for (auto _ : state) {
    for (int c = 0; c < 2; ++c) {
      const capture::Image& img = s.frames[c][k % s.frames[c].size()];
      for (size_t i = 0; i < grey.size(); ++i) {
        const uint8_t* p = img.pixels.data() + 3 * i;
        grey[i] = static_cast<uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8);
      }
      benchmark::DoNotOptimize(grey.data());
    }
    ++k;
  }
}
BENCHMARK(BM_Baseline_TwoFramesToGrey)->Unit(benchmark::kMillisecond);

void BM_RenderVirtualFrame(benchmark::State& state) {
  Scene& s = scene();
  uint64_t k = 0;
  capture::Image out;  // reused, as the virtual camera renders into its frame
  for (auto _ : state) {
    RigState st;
    st.t_s = static_cast<double>(k) / 60;
    s.rig.render(0, st, k++, out);
    benchmark::DoNotOptimize(out.pixels.data());
  }
}
BENCHMARK(BM_RenderVirtualFrame)->Unit(benchmark::kMillisecond);

// The least any camera backend does per frame: copy a 648×484 colour frame
// into the buffer it hands over.
void BM_Baseline_CopyFrame(benchmark::State& state) {
  const capture::Image& src = scene().frames[0][0];
  capture::Image out(src.width, src.height, src.format);
  for (auto _ : state) {
    std::memcpy(out.pixels.data(), src.pixels.data(), src.pixels.size());
    benchmark::DoNotOptimize(out.pixels.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Baseline_CopyFrame)->Unit(benchmark::kMillisecond);

// The second view's suggestion the panel computes every frame while a marker
// is asked for (here the lower lip centre, 8.2, with every other marker placed
// in both views: the head pose and the search along the ray).
void BM_SuggestInSecondView(benchmark::State& state) {
  Scene& s = scene();
  const MarkerSet& set = s.rig.markers();
  std::vector<MarkerObservation> views[2];
  for (int c = 0; c < 2; ++c)
    for (size_t i = 0; i < set.size(); ++i)
      views[c].push_back({s.start[c][i], 1.0, MarkerState::kTracking});
  const int lip = set.index_of("8.2");
  views[1][static_cast<size_t>(lip)] = {};
  for (auto _ : state) {
    auto p = suggest_in_second_view(set, s.rig.calibration(), views[0], views[1], 1, lip,
                                    s.frames[1][0]);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_SuggestInSecondView)->Unit(benchmark::kMillisecond);

const bool kRatios = [] {
  bench::report_ratio("track+triangulate / two frames to grey", "BM_TrackAndTriangulate27Markers",
                      "BM_Baseline_TwoFramesToGrey", "tracking under 3 ms a frame pair");
  bench::report_ratio("virtual camera frame / frame copy", "BM_RenderVirtualFrame",
                      "BM_Baseline_CopyFrame",
                      "none: the simulated rig's cost on the live machine");
  bench::report_ratio("second view's suggestion / track+triangulate", "BM_SuggestInSecondView",
                      "BM_TrackAndTriangulate27Markers",
                      "well under 1: computed beside the tracking while placing");
  return true;
}();

}  // namespace
}  // namespace speechface::vision
