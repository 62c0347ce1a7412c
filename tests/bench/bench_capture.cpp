// Capture targets (issue 3):
//   CPU for capture + ring + recording of two 648×484 cameras at 60 fps and the
//   microphone, with at least 2× headroom on this 2-core machine;
//   the writer's sustained throughput against the rate two cameras produce.
// The cameras are real GigE Vision streams (arv-fake-gv-camera-0.8 on
// loopback, started here); their own processes' CPU is not counted.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <random>
#include <thread>

#include "bench_ratio.h"
#include "capture/take.h"
#include "capture_session.h"
#include "child_process.h"
#include "devices.h"
#include "test_paths.h"

namespace speechface {
namespace {

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

capture::Frame random_frame(int camera, uint64_t seq, capture::PixelFormat f) {
  capture::Frame fr;
  fr.info = {camera, seq, static_cast<int64_t>(seq) * 16'666'667, -1, capture::FrameStatus::kOk};
  fr.image = capture::Image(648, 484, f);
  // Camera-like content: smooth gradients with noise (random bytes would not compress at all).
  std::mt19937 rng(static_cast<unsigned>(seq));
  std::normal_distribution<float> n(0.0f, 2.0f);
  for (int y = 0; y < 484; ++y) {
    uint8_t* row = fr.image.row(y);
    for (size_t x = 0; x < fr.image.stride(); ++x) {
      row[x] = static_cast<uint8_t>(
          std::clamp(80.0f + 0.1f * static_cast<float>(x) + 0.2f * static_cast<float>(y) + n(rng),
                     0.0f, 255.0f));
    }
  }
  return fr;
}

void writer_throughput(benchmark::State& state, capture::PixelFormat format, const char* codec) {
  std::vector<capture::Frame> frames;
  for (int i = 0; i < 8; ++i)
    frames.push_back(random_frame(i % 2, static_cast<uint64_t>(i), format));
  const auto dir = test::fresh_temp_dir("bench-writer");
  capture::TakeInfo info;
  info.cameras = {{"a", 648, 484, format, 60}, {"b", 648, 484, format, 60}};
  info.microphone = {"m", 16000};
  info.video_codec = codec;
  int64_t written = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir / "t");
    capture::TakeWriter w(dir / "t", info);
    for (int k = 0; k < 120; ++k) {  // one second of two cameras
      capture::Frame f = frames[static_cast<size_t>(k % 8)];
      f.info.camera = k % 2;
      f.info.sequence = static_cast<uint64_t>(k / 2);
      w.write_frame(f);
    }
    w.finish("complete", {});
    written += 120;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(written), benchmark::Counter::kIsRate);
  // Against what two cameras at 60 fps produce (120 frames a second).
  state.counters["x_two_cameras"] =
      benchmark::Counter(static_cast<double>(written) / 120.0, benchmark::Counter::kIsRate);
}
void BM_Writer_Rgb_Ffvhuff(benchmark::State& s) {
  writer_throughput(s, capture::PixelFormat::kRgb8, "ffvhuff");
}
void BM_Writer_Mono_Ffvhuff(benchmark::State& s) {
  writer_throughput(s, capture::PixelFormat::kMono8, "ffvhuff");
}
void BM_Writer_Rgb_Ffv1(benchmark::State& s) {
  writer_throughput(s, capture::PixelFormat::kRgb8, "ffv1");
}
BENCHMARK(BM_Writer_Rgb_Ffvhuff)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Writer_Mono_Ffvhuff)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Writer_Rgb_Ffv1)->Unit(benchmark::kMillisecond)->Iterations(1);

// Two GigE cameras (648×484 Mono8, the fake camera's format) and a paced ALSA
// null microphone for 10 s; `record` decides whether the recorder runs.
void session_cpu(benchmark::State& state, bool record) {
  auto a = test::start_fake_gige_camera(21);
  auto b = test::start_fake_gige_camera(22);
  if (!a || !b) {
    state.SkipWithError("arv-fake-gv-camera-0.8 or loopback aliases (root) unavailable");
    return;
  }
  capture::CameraSettings s;
  s.width = 648;
  s.height = 484;
  app::SimulationOptions sim;
  sim.pace_microphone = true;
  for (auto _ : state) {
    app::CaptureSession session(
        app::open_devices({"aravis:127.0.0.21", "aravis:127.0.0.22"}, "alsa:null", s, sim).cameras,
        nullptr);
    session.start();
    session.wait_until_streaming(30, 10);
    const auto dir = test::fresh_temp_dir("bench-session") / "t";
    const double cpu0 = process_cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    if (record) session.start_recording(dir, {});
    std::this_thread::sleep_for(std::chrono::seconds(10));
    if (record) session.stop_recording();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cores = (process_cpu_s() - cpu0) / wall;
    session.stop();
    state.SetIterationTime(cores);  // "time" = cores used, so the ratio below is of CPU
    state.counters["cores_used"] = cores;
    state.counters["cpu_per_camera_pct"] = 100.0 * cores / 2;
    state.counters["headroom_on_2_cores"] = 2.0 / cores;
  }
}
void BM_Session_CaptureAndRing(benchmark::State& s) {
  session_cpu(s, false);
}
void BM_Session_CaptureRingAndRecording(benchmark::State& s) {
  session_cpu(s, true);
}
BENCHMARK(BM_Session_CaptureAndRing)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Session_CaptureRingAndRecording)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

const bool kRatios = [] {
  bench::report_ratio("recording's CPU / capture+ring alone",
                      "BM_Session_CaptureRingAndRecording/iterations:1/manual_time",
                      "BM_Session_CaptureAndRing/iterations:1/manual_time",
                      "headroom_on_2_cores >= 2");
  bench::report_ratio("writer time, ffv1 / ffvhuff (RGB)", "BM_Writer_Rgb_Ffv1/iterations:1",
                      "BM_Writer_Rgb_Ffvhuff/iterations:3", "ffvhuff x_two_cameras >= 2");
  return true;
}();

}  // namespace
}  // namespace speechface
