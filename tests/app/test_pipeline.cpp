// Record → track → corpus on the simulated rig, against the simulated
// speaker's known lips.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "assets.h"
#include "audio/corpus.h"
#include "audio/model.h"
#include "capture/csv.h"
#include "capture_session.h"
#include "devices.h"
#include "marker_fap_file.h"
#include "test_paths.h"
#include "vision/marker_init.h"
#include "vision/take_tracking.h"

namespace speechface {
namespace {

TEST(Pipeline, RecordedSimulatedTakesBecomeACorpusWithTheSpeakersLips) {
  const auto root = test::fresh_temp_dir("pipeline");
  app::SimulationOptions sim;
  sim.sentences = {"Pizzerias are convenient for a quick lunch."};
  app::Devices d = app::open_devices({"virtual:0", "virtual:1"}, "virtual", {}, sim);
  const auto rig = d.rig;
  const auto speaker = d.speaker;
  app::CaptureSession session(std::move(d.cameras), std::move(d.microphone));
  session.start();
  ASSERT_TRUE(session.wait_until_streaming(30, 10));
  capture::TakeInfo info;
  info.sentence = sim.sentences[0];
  info.repetition = 1;
  session.start_recording(root / "take", info, 240);
  while (session.status().recorded_slots < 240)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(session.stop_recording(), "complete");
  session.stop();

  capture::TakeReader take(root / "take");
  // The first frame's truth stands in for the operator's clicks.
  const auto t0 = static_cast<double>(take.frames().front().device_t_ns) / 1e9;
  vision::MarkerInit init;
  const vision::RigState s0 = app::simulated_state(*speaker, t0, 1.0);
  for (int c = 0; c < 2; ++c) {
    for (const auto& p : rig->marker_pixels(c, s0)) init.positions[c].push_back(p);
  }
  vision::TakeTrackingOptions options;
  options.keep_markers_in_head = true;
  const vision::TakeTrackingSummary s = vision::track_take(take, rig->markers(), rig->calibration(),
                                                           init, options, root / "corpus", "t1");
  EXPECT_EQ(s.frames, 240u);
  EXPECT_EQ(s.frames_with_lips, 240u);
  EXPECT_TRUE(s.lost.empty()) << s.lost.front();
  audio::add_take_to_corpus(root / "corpus", {"t1", info.sentence, 1, {}, {}},
                            root / "take" / "audio.wav");

  // Measured v1..v4 against the speaker's lips at each frame's time, both
  // relative to their mean over the first 30 frames (the neutral face).
  const capture::CsvTable traj = capture::read_csv(root / "corpus" / "t1.csv");
  std::vector<double> device_t;
  for (const auto& f : take.frames()) {
    if (f.camera == 0) device_t.push_back(static_cast<double>(f.device_t_ns) / 1e9);
  }
  ASSERT_EQ(traj.rows.size(), device_t.size());
  vision::LipParameters truth_neutral{};
  for (size_t k = 0; k < 30; ++k) {
    const auto l = speaker->lips_at(device_t[k]);
    for (size_t p = 0; p < 4; ++p) truth_neutral[p] += l[p] / 30.0;
  }
  double worst = 0;
  double range = 0;
  for (size_t k = 0; k < traj.rows.size(); ++k) {
    const auto l = speaker->lips_at(device_t[k]);
    for (size_t p = 0; p < 4; ++p) {
      worst = std::max(
          worst, std::abs(traj.number(k, static_cast<int>(p + 1)) - (l[p] - truth_neutral[p])));
      range = std::max(range, std::abs(l[p] - truth_neutral[p]));
    }
  }
  EXPECT_GT(range, 3.0) << "the speaker's lips should move several mm";
  EXPECT_LT(worst, 0.5) << "worst v1..v4 error through record, track and reconstruction, mm";

  // The markers themselves as FAPs (track --fap): the jaw's FAP follows v3,
  // and the corners' stretch is half the widening v1.
  const render::FapSequence faps =
      app::marker_fap_sequence(rig->markers(), s.markers_in_head, 30, 60.0, "t1");
  ASSERT_EQ(faps.frames.size(), 240u);
  const double mns = (47.0 - (58.0 + 70.0) / 2) * -1 / 1024, mw = 50.0 / 1024;  // mpeg4_27.csv
  double worst_jaw = 0, worst_corner = 0;
  for (size_t k = 0; k < faps.frames.size(); ++k) {
    const auto l = speaker->lips_at(device_t[k]);
    ASSERT_TRUE(faps.frames[k].has(3) && faps.frames[k].has(53)) << "frame " << k;
    worst_jaw =
        std::max(worst_jaw, std::abs(faps.frames[k].get(3) * mns - (l[2] - truth_neutral[2])));
    worst_corner = std::max(worst_corner,
                            std::abs(faps.frames[k].get(53) * mw - (l[0] - truth_neutral[0]) / 2));
  }
  // open_jaw is the chin's vertical drop; v3 the nose-to-chin distance, which
  // the jaw's swing forward also changes a little.
  EXPECT_LT(worst_jaw, 0.8) << "open_jaw against v3, mm";
  EXPECT_LT(worst_corner, 0.5) << "stretch_l_cornerlip_o against v1 / 2, mm";

  // The corpus holds the take and loads: audio and trajectory agree in length.
  const auto corpus = audio::open_corpus(root / "corpus");
  ASSERT_EQ(corpus.takes.size(), 1u);
  const auto takes = audio::load_corpus(corpus, audio::FeatureOptions{});
  EXPECT_NEAR(static_cast<double>(takes[0].features.rows), 240.0, 2.0);
}

// How long the AV ring keeps video (the panel's hold, H, may last that long)
// follows the cameras' frame rate: 2 s of it, and never under 8 frames.
TEST(Pipeline, TheRingKeepsTwoSecondsOfVideoAtTheCamerasRate) {
  for (const auto& [fps, kept_s] : {std::pair{60.0, 2.0}, {30.0, 2.0}, {2.0, 4.0}}) {
    app::SimulationOptions sim;
    sim.sentences = {"Pizzerias are convenient for a quick lunch."};
    capture::CameraSettings settings;
    settings.fps = fps;
    app::Devices d = app::open_devices({"virtual:0", "virtual:1"}, "none", settings, sim);
    app::CaptureSession session(std::move(d.cameras), std::move(d.microphone));
    session.start();
    EXPECT_DOUBLE_EQ(session.video_kept_s(), kept_s) << fps << " fps";
    session.stop();
  }
}

// A microphone that can be unplugged: then its reads fail, as ALSA's do for a
// device that is gone. (No sound card here: the simulated microphone speaks
// until then.)
class UnpluggableMicrophone : public capture::Microphone {
 public:
  explicit UnpluggableMicrophone(std::unique_ptr<capture::Microphone> inner)
      : inner_(std::move(inner)) {}
  void unplug() { unplugged_ = true; }
  capture::MicrophoneDescription description() const override { return inner_->description(); }
  void start() override { inner_->start(); }
  capture::GrabStatus read(capture::AudioChunk& out, int timeout_ms) override {
    if (unplugged_) return capture::GrabStatus::kError;
    return inner_->read(out, timeout_ms);
  }
  void stop() override { inner_->stop(); }
  capture::MicrophoneCounters counters() const override { return inner_->counters(); }
  std::string last_error() const override {
    return unplugged_ ? "No such device (unplugged)" : inner_->last_error();
  }

 private:
  std::unique_ptr<capture::Microphone> inner_;
  std::atomic<bool> unplugged_{false};
};

// A microphone that stops mid-take is reported with its reason, the take
// lists where it ended and is marked incomplete, the cameras go on filling the
// ring and the take, and no new take starts until the devices do again.
TEST(Pipeline, AMicrophoneThatStopsMidTakeIsReportedAndTheCamerasGoOn) {
  const auto root = test::fresh_temp_dir("pipeline-mic-ends");
  app::SimulationOptions sim;
  sim.sentences = {"Pizzerias are convenient for a quick lunch."};
  app::Devices d = app::open_devices({"virtual:0", "virtual:1"}, "virtual", {}, sim);
  auto owned = std::make_unique<UnpluggableMicrophone>(std::move(d.microphone));
  UnpluggableMicrophone& mic = *owned;
  app::CaptureSession session(std::move(d.cameras), std::move(owned));
  session.start();
  ASSERT_TRUE(session.wait_until_streaming(10, 10));
  capture::TakeInfo info;
  info.sentence = sim.sentences[0];
  session.start_recording(root / "take", info, 180);
  while (session.status().recorded_slots < 60)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_TRUE(session.status().microphone.running);
  mic.unplug();  // a second into the take
  while (session.status().recorded_slots < 180)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  // The take is kept, but is not complete: it is not one of the script's
  // recorded takes, and is neither tracked nor trained on.
  const std::string status = "incomplete: microphone: No such device (unplugged)";
  EXPECT_EQ(session.stop_recording(), status);
  const app::SessionStatus st = session.status();
  EXPECT_FALSE(st.microphone.running);
  EXPECT_NE(st.microphone.error.find("No such device (unplugged)"), std::string::npos)
      << st.microphone.error;
  for (const auto& c : st.cameras) EXPECT_TRUE(c.running) << c.error;
  // Another take is refused until the devices are started again.
  try {
    session.start_recording(root / "take2", info, 60);
    ADD_FAILURE() << "recorded without a microphone";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the microphone has stopped (No such device (unplugged)); "
                                         "start the devices again"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(root / "take2"));
  session.stop();

  capture::TakeReader take(root / "take");
  EXPECT_EQ(take.info().status, status);
  const capture::TakeSummary s = take.summarize();
  EXPECT_EQ(s.slots, 180);
  EXPECT_GE(s.pairs, 175) << "the cameras did not go on";
  // Where the microphone ended is in the take, with the reason.
  int64_t ended_ns = -1;
  for (const capture::Gap& g : take.gaps()) {
    if (g.kind == capture::GapKind::kDeviceEnded && g.device == -1) {
      EXPECT_EQ(ended_ns, -1) << "the microphone ended twice";
      ended_ns = g.from_t_ns;
      EXPECT_NE(g.reason.find("unplugged"), std::string::npos) << g.reason;
    }
  }
  ASSERT_GE(ended_ns, 0) << "the take does not say the microphone ended";
  // The audio keeps the video's timeline: the slots after the end still span
  // their 1/60 s, every sample of it listed as lost (silence in audio.wav).
  ASSERT_EQ(take.slots().size(), 180u);
  const int64_t period_ns = 1'000'000'000 / 60;
  int64_t lost_listed = 0, slots_before = 0;
  for (const capture::Gap& g : take.gaps()) {
    if (g.kind != capture::GapKind::kAudioSamples) continue;
    lost_listed += g.count;
    EXPECT_GT(g.to_t_ns, ended_ns - 3 * period_ns) << "audio lost before the microphone ended";
  }
  for (const auto& slot : take.slots()) slots_before += slot.t_ns + period_ns < ended_ns;
  EXPECT_GE(slots_before, 55) << "the microphone ended a second into the take";
  EXPECT_GT(lost_listed, 0);
  EXPECT_EQ(s.audio_lost_samples, lost_listed);
  EXPECT_NEAR(static_cast<double>(lost_listed),
              (180.0 - static_cast<double>(slots_before)) * 16000 / 60, 3 * 16000 / 60);
}

}  // namespace
}  // namespace speechface
