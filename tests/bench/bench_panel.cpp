// The operator panel live (issue 6): frame time of the whole panel on the
// simulated rig (cameras, tracking, live lip-sync, the face) against an empty
// Dear ImGui frame in the same window setup and the same 60 fps pacing (ratio
// 1.0: the panel keeps 60 fps), and the live lip-sync latency, paper mode and
// causal, against its look-ahead (the part no implementation can avoid); and
// the presenter's view (the face alone, filling the window).
// Needs a display (./run.sh bench uses Xvfb when there is none).
#include <benchmark/benchmark.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench_ratio.h"
#include "panel_app.h"
#include "panel_window.h"

namespace speechface::app {
namespace {

constexpr int kFrames = 600;  // 10 s at 60 fps

void BM_Panel_SimulatedRig_Live(benchmark::State& state) {
  const bool causal = state.range(0) != 0;
  const bool present = state.range(1) != 0;
  const auto dir = std::filesystem::temp_directory_path() / "speechface-bench-panel";
  nlohmann::json s;
  std::vector<double> fps;
  for (auto _ : state) {
    PanelAppOptions o;
    o.live.session_dir = dir;
    o.live.causal = causal;
    o.present = present;
    o.frames = kFrames;
    o.wait_for_model = true;
    o.state_file = (dir / "state.json").string();
    try {
      run_panel(o);
    } catch (const std::exception& e) {  // no display, no OpenGL 3.3: what GLFW said
      return state.SkipWithError(e.what());
    }
    // Per frame: the median of the panel's own frame rate, second by second,
    // leaving out its first two seconds (the run's wall time would include
    // starting the devices and the model; one second alone varies by a tenth).
    s = nlohmann::json::parse(std::ifstream(o.state_file));
    fps = s["fps_seconds"].get<std::vector<double>>();
    if (fps.size() > 4) fps.erase(fps.begin(), fps.begin() + 2);
    if (fps.empty()) return state.SkipWithError("the panel ran less than a second");
    std::sort(fps.begin(), fps.end());
    state.SetIterationTime(1.0 / fps[fps.size() / 2]);
  }
  state.counters["fps"] = fps[fps.size() / 2];
  state.counters["fps_worst_second"] = fps.front();
  state.counters["face_ms"] = s["frame_ms"]["face"].get<double>();
  state.counters["ui_ms"] = s["frame_ms"]["ui"].get<double>();
  state.counters["swap_ms"] = s["frame_ms"]["swap"].get<double>();
  state.counters["latency_ms"] = s["latency_ms"].get<double>();
  state.counters["latency_p95_ms"] = s["latency_p95_ms"].get<double>();
  state.counters["lookahead_ms"] = s["lookahead_ms"].get<double>();
  state.counters["latency_over_lookahead_ms"] =
      s["latency_ms"].get<double>() - s["lookahead_ms"].get<double>();
}
BENCHMARK(BM_Panel_SimulatedRig_Live)
    ->ArgNames({"causal", "present"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

void BM_Baseline_EmptyImGuiFrame(benchmark::State& state) {
  std::unique_ptr<PanelWindow> opened;
  try {
    opened = std::make_unique<PanelWindow>(1600, 900, "speechface baseline");
  } catch (const std::exception& e) {
    return state.SkipWithError(e.what());
  }
  PanelWindow& window = *opened;
  int frames = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    window.poll();
    window.new_frame();
    ImGui::Begin("empty");
    ImGui::Text("frame %d", frames++);
    ImGui::End();
    window.render();
    window.present();
    window.pace();
    const auto t1 = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
    t0 = t1;
  }
}
BENCHMARK(BM_Baseline_EmptyImGuiFrame)
    ->Iterations(kFrames / 2)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

const bool kRatios = [] {
  bench::report_ratio("panel frame (paper mode) / empty ImGui frame",
                      "BM_Panel_SimulatedRig_Live/causal:0/present:0/iterations:1/manual_time",
                      "BM_Baseline_EmptyImGuiFrame/iterations:300/manual_time",
                      "1.0 (60 fps with everything live)");
  bench::report_ratio("panel frame (causal mode) / empty ImGui frame",
                      "BM_Panel_SimulatedRig_Live/causal:1/present:0/iterations:1/manual_time",
                      "BM_Baseline_EmptyImGuiFrame/iterations:300/manual_time",
                      "1.0 (60 fps with everything live)");
  bench::report_ratio("presenter's view (the face alone) / empty ImGui frame",
                      "BM_Panel_SimulatedRig_Live/causal:0/present:1/iterations:1/manual_time",
                      "BM_Baseline_EmptyImGuiFrame/iterations:300/manual_time", "1.0 (60 fps)");
  return true;
}();

}  // namespace
}  // namespace speechface::app
