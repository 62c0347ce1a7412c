// Record → track → corpus on the simulated rig, against the simulated
// speaker's known lips.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace speechface
