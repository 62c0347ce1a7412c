// speechface record --camera ID --camera ID --mic DEV --seconds N --out DIR [--sentence TEXT]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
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
#include "vision/marker_init.h"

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
  bool pace_mic = false;
  std::string codec = "ffvhuff";
  std::string pixel_format;
};

// On the simulated rig the marker positions of the first frame are known: they
// stand in for the operator's clicks (sim_init.csv), with the rig's exact
// calibration (sim_calibration.yml), so the take can be tracked headless.
void write_simulated_init(const std::filesystem::path& dir, const vision::VirtualRig& rig,
                          const audio::SpeakerTimeline& speaker, double sway) {
  capture::TakeReader take(dir);
  if (take.frames().empty()) return;
  const double t_s = static_cast<double>(take.frames().front().device_t_ns) / 1e9;
  const vision::RigState state = simulated_state(speaker, t_s, sway);
  vision::MarkerInit init;
  for (int c = 0; c < 2; ++c) {
    for (const vision::Vec2& p : rig.marker_pixels(c, state)) init.positions[c].push_back(p);
  }
  vision::write_marker_init(dir / "sim_init.csv", rig.markers(), init);
  rig.calibration().save(dir / "sim_calibration.yml");
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void run_record(const RecordArgs& a) {
  capture::CameraSettings settings;
  settings.fps = a.fps;
  settings.pixel_format = a.pixel_format;
  SimulationOptions sim;
  sim.pace_microphone = a.pace_mic;
  sim.seed = static_cast<unsigned>(a.repetition);  // each repetition said a little differently
  sim.sentences = a.sentence.empty()
                      ? capture::read_sentence_script(asset_path("scripts/paper_timit5.txt"))
                      : std::vector<std::string>{a.sentence};
  Devices devices = open_devices(a.cameras, a.mic, settings, sim);
  const auto rig = devices.rig;
  const auto speaker = devices.speaker;
  const auto sim_epoch = devices.sim_epoch;
  CaptureSession session(std::move(devices.cameras), std::move(devices.microphone));
  session.start();
  // Record once every stream flows in step, as an operator starts on a running preview.
  if (!session.wait_until_streaming(30, 10.0)) {
    const SessionStatus st = session.status();
    std::string why;
    for (const auto& c : st.cameras) {
      why += "\n  " + c.id + ": " +
             (c.running ? std::to_string(c.camera.completed) + " frames" : "stopped: " + c.error);
    }
    throw std::runtime_error("the cameras did not start streaming together within 10 s:" + why);
  }
  g_interrupted = false;
  std::signal(SIGINT, [](int) { g_interrupted = true; });
  std::signal(SIGTERM, [](int) { g_interrupted = true; });
  if (speaker && sim_epoch->load() != 0) {
    // The simulated speaker says its script round and round: as an operator
    // waits for the speaker, the take starts half a second before the next
    // sentence the speaker begins, with the face at rest.
    const auto sample_now = [&] { return simulated_sample_now(*sim_epoch, *speaker); };
    const int64_t now = sample_now();
    int64_t start = INT64_MAX;
    for (size_t i = 0; i < speaker->sentences().size(); ++i)
      start = std::min(start, speaker->next_lead_in(i, speaker->sample_rate_hz() / 2, now));
    while (!g_interrupted && sample_now() < start)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (g_interrupted) {
      session.stop();
      throw std::runtime_error("interrupted while waiting for the speaker: nothing recorded");
    }
  }
  capture::TakeInfo info;
  info.speaker = a.speaker;
  info.sentence = a.sentence;
  info.repetition = a.repetition;
  info.calibration_file = a.calib.empty() && rig ? "sim_calibration.yml" : a.calib;
  info.start_time_utc = utc_now();
  info.video_codec = a.codec;
  const auto slots =
      static_cast<int64_t>(std::llround(a.seconds * session.camera_descriptions().front().fps));
  session.start_recording(a.out, info, slots);
  std::string stop_reason;
  while (!g_interrupted) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const SessionStatus st = session.status();
    if (!st.recording) {
      stop_reason = st.recording_error;
      break;
    }
    bool any_camera = false;
    for (const auto& c : st.cameras) any_camera = any_camera || c.running;
    if (!any_camera) break;
    if (st.recorded_slots >= slots) break;  // exactly the asked length
  }
  const std::string status = session.stop_recording();
  session.stop();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (rig && a.cameras.size() == 2) write_simulated_init(a.out, *rig, *speaker, sim.sway);
  std::printf("take %s: %s\n", a.out.c_str(), status.c_str());
  print_take_summary(stdout, capture::TakeReader(a.out).summarize());
  if (!stop_reason.empty()) throw std::runtime_error("the take stopped early: " + stop_reason);
  if (status.rfind("incomplete", 0) == 0)
    throw std::runtime_error("the take is " + status + "; check the device and record it again");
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
                "What the speaker says (and the simulated speaker speaks; on the simulated "
                "rig the take starts 0.5 s before the speaker next begins a sentence)");
  c->add_option("--speaker", args->speaker, "Speaker's name for take.json");
  c->add_option("--repetition", args->repetition, "Repetition number for take.json")
      ->capture_default_str();
  c->add_option("--calib", args->calib, "Calibration file the take goes with");
  c->add_option("--fps", args->fps, "Frame rate (§3: 60)")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  c->add_flag("--pace-mic", args->pace_mic,
              "Keep real time for an ALSA device that runs faster (the null or file plugin)");
  c->add_option("--codec", args->codec,
                "Lossless video codec: ffvhuff (fast) or ffv1 (smaller, slower)")
      ->check(CLI::IsMember({"ffvhuff", "ffv1"}))
      ->capture_default_str();
  c->add_option("--pixel-format", args->pixel_format,
                "Camera pixel format, e.g. Mono8, RGB8, BayerRG8");
  c->callback([args] { run_record(*args); });
}

}  // namespace speechface::app
