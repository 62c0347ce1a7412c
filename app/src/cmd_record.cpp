// speechface record --camera ID --camera ID --mic DEV --seconds N --out DIR [--sentence TEXT]
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <memory>
#include <thread>

#include "assets.h"
#include "capture/sentence_script.h"
#include "capture_session.h"
#include "commands.h"
#include "devices.h"
#include "take_report.h"

namespace speechface::app {
namespace {

std::atomic<bool> g_interrupted{false};

struct RecordArgs {
  std::vector<std::string> cameras;
  std::string mic = "virtual";
  double seconds = 10;
  std::string out;
  std::string sentence;
  std::string speaker;
  int repetition = 1;
  std::string calib;
  double fps = 60;
  bool fast = false;
};

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void run_record(const RecordArgs& a) {
  capture::CameraSettings settings;
  settings.fps = a.fps;
  settings.realtime = !a.fast;
  SimulationOptions sim;
  sim.sentences = a.sentence.empty()
                      ? capture::read_sentence_script(asset_path("scripts/paper_timit5.txt"))
                      : std::vector<std::string>{a.sentence};
  Devices devices = open_devices(a.cameras, a.mic, settings, sim);
  CaptureSession session(std::move(devices.cameras), std::move(devices.microphone));
  session.start();
  capture::TakeInfo info;
  info.speaker = a.speaker;
  info.sentence = a.sentence;
  info.repetition = a.repetition;
  info.calibration_file = a.calib;
  info.start_time_utc = utc_now();
  session.start_recording(a.out, info);
  g_interrupted = false;
  std::signal(SIGINT, [](int) { g_interrupted = true; });
  std::signal(SIGTERM, [](int) { g_interrupted = true; });
  const auto start = std::chrono::steady_clock::now();
  std::string stop_reason;
  while (!g_interrupted) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const SessionStatus st = session.status();
    if (!st.recording) {
      stop_reason = st.recording_error;
      break;
    }
    bool any_camera = false;
    for (const auto& c : st.cameras) any_camera = any_camera || c.running;
    if (!any_camera) break;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed >= a.seconds && !a.fast) break;
    if (a.fast && static_cast<double>(st.recorded_slots) >= a.seconds * a.fps) break;
  }
  const std::string status = session.stop_recording();
  session.stop();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::printf("take %s: %s\n", a.out.c_str(), status.c_str());
  print_take_summary(stdout, capture::TakeReader(a.out).summarize());
  if (!stop_reason.empty()) throw std::runtime_error("the take stopped early: " + stop_reason);
}

}  // namespace

void register_record(CLI::App& app) {
  auto args = std::make_shared<RecordArgs>();
  CLI::App* c = app.add_subcommand(
      "record",
      "Record a take (headless): cameras and microphone into the AV ring and onto disk.\n"
      "Example: speechface record --camera virtual:0 --camera virtual:1 --mic virtual --seconds 10 "
      "--out takes/t1");
  c->add_option("--camera", args->cameras,
                "Camera, once per camera (1 or 2): virtual:0|1, aravis:<id>, v4l2:/dev/videoN, "
                "replay:<take>[:<cam>]")
      ->required()
      ->expected(1, 2);
  c->add_option("--mic", args->mic, "Microphone: virtual, alsa:<pcm> or none")
      ->capture_default_str();
  c->add_option("--seconds", args->seconds, "Length of the take")
      ->check(CLI::Range(0.1, 36000.0))
      ->capture_default_str();
  c->add_option("--out", args->out, "New take directory")->required();
  c->add_option("--sentence", args->sentence,
                "What the speaker says (and the simulated speaker speaks)");
  c->add_option("--speaker", args->speaker, "Speaker's name for take.json");
  c->add_option("--repetition", args->repetition, "Repetition number for take.json")
      ->capture_default_str();
  c->add_option("--calib", args->calib, "Calibration file the take goes with");
  c->add_option("--fps", args->fps, "Frame rate (§3: 60)")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  c->add_flag("--fast", args->fast, "Virtual and replay devices as fast as possible (tests)");
  c->callback([args] { run_record(*args); });
}

}  // namespace speechface::app
