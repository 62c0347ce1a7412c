// Real devices without hardware: GigE Vision cameras (arv-fake-gv-camera on
// loopback), an ALSA microphone (the file plugin) and the simulated rig, through
// the whole capture session: threads, ring, recorder, take.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <thread>

#include "capture/alsa_playback.h"
#include "capture/aravis_camera.h"
#include "capture/take.h"
#include "capture_session.h"
#include "child_process.h"
#include "devices.h"
#include "raw_pcm.h"
#include "test_paths.h"

namespace speechface {
namespace {

using namespace std::chrono_literals;

// A raw 16 kHz S16_LE file behind an ALSA pcm "sftest" (file plugin, null
// slave), set up through $HOME/.asoundrc for this test process.
std::filesystem::path alsa_file_microphone(const std::filesystem::path& home, double seconds) {
  const auto raw = home / "speech.raw";
  std::ofstream out(raw, std::ios::binary);
  for (int64_t i = 0; i < static_cast<int64_t>(seconds * 16000); ++i) {
    const auto v = static_cast<int16_t>((i * 7919) % 20000 - 10000);  // every sample distinct-ish
    out.write(reinterpret_cast<const char*>(&v), 2);
  }
  out.close();
  std::ofstream(home / ".asoundrc")
      << "pcm.sftest {\n type file\n slave.pcm \"null\"\n file \"/dev/null\"\n infile \""
      << raw.string() << "\"\n format \"raw\"\n}\n";
  setenv("HOME", home.c_str(), 1);
  return raw;
}

// The fake camera's test pattern: p(x, y) = (p(0, 0) + x + y) mod 255.
bool is_fake_pattern(const capture::Image& img) {
  const int base = img.pixels[0];
  for (int y = 0; y < img.height; ++y) {
    const uint8_t* row = img.row(y);
    for (int x = 0; x < img.width; ++x) {
      if (row[x] != (base + x + y) % 255) return false;
    }
  }
  return true;
}

// The fake camera sleeps to the next multiple of its frame period of real
// time (16 666 µs at 60 fps) and stamps each frame as it fills it, so a frame's
// period is floor(device time / period): one grid for both cameras, which run
// on this machine's clock. It also skips periods of its own when it stalls
// (~100 ms when a control packet meets a frame deadline: AravisProject/aravis#1089).
constexpr int64_t kFakePeriodNs = 16'666'000;

int64_t fake_period(const capture::FrameRecord& f) {
  return f.device_t_ns / kFakePeriodNs;
}

// A fake camera scheduled late stamps its frame well into the period: its
// timestamp no longer says which period it belongs to, nor where to pair it.
bool stamped_late(const capture::FrameRecord& f) {
  return f.device_t_ns % kFakePeriodNs > kFakePeriodNs / 4;
}

struct PeriodCount {
  int64_t periods = 0;    // periods in which some camera sent a frame
  int64_t both = 0;       // ...in which both did
  int64_t late = 0;       // frames stamped late
  int64_t mispaired = 0;  // slots pairing frames of two different periods
  int64_t repeats = 0;    // a camera's frames in a period it already had one in
};

PeriodCount count_periods(const capture::TakeReader& take) {
  PeriodCount n;
  std::map<int64_t, int> cameras;                         // period → bit per camera
  std::map<std::pair<int, uint64_t>, int64_t> period_of;  // (camera, sequence) → period
  for (const auto& f : take.frames()) {
    const int bit = 1 << f.camera;
    n.repeats += (cameras[fake_period(f)] & bit) != 0;
    cameras[fake_period(f)] |= bit;
    period_of[{f.camera, f.sequence}] = fake_period(f);
    n.late += stamped_late(f);
  }
  n.periods = static_cast<int64_t>(cameras.size());
  for (const auto& [period, bits] : cameras) n.both += bits == 3;
  for (const auto& slot : take.slots()) {
    if (slot.sequence[0] >= 0 && slot.sequence[1] >= 0) {
      n.mispaired += period_of[{0, static_cast<uint64_t>(slot.sequence[0])}] !=
                     period_of[{1, static_cast<uint64_t>(slot.sequence[1])}];
    }
  }
  return n;
}

struct Recorded {
  std::filesystem::path dir;
  int64_t first_slot = 0;
};

// Records a take; its final status must start with `status`.
Recorded record(app::Devices devices, const std::filesystem::path& dir, int slots,
                const std::function<void(int64_t)>& during = {},
                const std::string& status = "complete") {
  app::CaptureSession session(std::move(devices.cameras), std::move(devices.microphone));
  session.start();
  EXPECT_TRUE(session.wait_until_streaming(30, 10.0));
  Recorded r{dir, session.start_recording(dir, capture::TakeInfo{}, slots)};
  const auto start = std::chrono::steady_clock::now();
  while (session.status().recorded_slots < slots &&
         std::chrono::steady_clock::now() - start < 60s) {
    std::this_thread::sleep_for(20ms);
    if (during) during(session.status().slots - r.first_slot);
  }
  const std::string got = session.stop_recording();
  session.stop();
  EXPECT_EQ(got.rfind(status, 0), 0u) << got;
  return r;
}

capture::CameraSettings gige_settings(int width = 648, int height = 484) {
  capture::CameraSettings s;
  s.width = width;  // §3: 648×484 at 60 fps
  s.height = height;
  s.fps = 60;
  return s;
}

TEST(GigE, TwoFakeCamerasAndAFileMicrophoneForTenSeconds) {
  auto cam_a = test::start_fake_gige_camera(11);
  auto cam_b = test::start_fake_gige_camera(12);
  if (!cam_a || !cam_b)
    GTEST_SKIP() << "arv-fake-gv-camera-0.8 or loopback aliases (root) unavailable";
  const auto home = test::fresh_temp_dir("gige-home");
  const auto raw = alsa_file_microphone(home, 14.0);
  app::SimulationOptions sim;
  sim.pace_microphone = true;
  const auto dir = test::fresh_temp_dir("gige") / "take";
  record(app::open_devices({"aravis:127.0.0.11", "aravis:127.0.0.12"}, "alsa:sftest",
                           gige_settings(), sim),
         dir, 600);

  capture::TakeReader take(dir);
  const capture::TakeSummary s = take.summarize();
  EXPECT_EQ(s.slots, 600);
  for (int c = 0; c < 2; ++c) {
    // Nothing the camera sent was lost: its sequence numbers run without a gap...
    uint64_t first = UINT64_MAX, last = 0;
    int64_t n = 0;
    for (const auto& f : take.frames()) {
      if (f.camera != c) continue;
      first = std::min(first, f.sequence);
      last = std::max(last, f.sequence);
      ++n;
      EXPECT_EQ(f.status, capture::FrameStatus::kOk);
    }
    EXPECT_EQ(static_cast<int64_t>(last - first + 1), n) << "camera " << c;
    EXPECT_EQ(s.cameras[static_cast<size_t>(c)].missing, 0);
    RecordProperty("camera" + std::to_string(c) + "_frames", std::to_string(n));
  }
  // ...and the 600 slots are the 600 frame periods the cameras sent in, each
  // pairing the two cameras' frames of one period where both sent one (the
  // frames carry the cameras' own timestamps on the host clock, so a frame
  // that arrives late still pairs). Only frames the fake camera itself stamped
  // late may land a slot off.
  const PeriodCount p = count_periods(take);
  EXPECT_EQ(p.repeats, 0);
  EXPECT_NEAR(static_cast<double>(p.periods), 600.0, static_cast<double>(p.late));
  EXPECT_NEAR(static_cast<double>(s.pairs), static_cast<double>(p.both),
              static_cast<double>(p.late));
  EXPECT_LE(p.mispaired, p.late);
  RecordProperty("periods_with_both_cameras", std::to_string(p.both));
  RecordProperty("frames_stamped_late", std::to_string(p.late));
  // Every kept frame is the camera's pattern, bit for bit.
  capture::FrameRecord rec;
  capture::Image img;
  int checked = 0;
  while (take.next_frame(0, rec, img) && checked < 100) {
    EXPECT_EQ(img.width, 648);
    EXPECT_TRUE(is_fake_pattern(img)) << "frame " << rec.sequence;
    ++checked;
  }
  // The audio is the input file, bit for bit, over the recorded span.
  const std::vector<int16_t> input = test::read_raw_pcm(raw);
  const std::vector<int16_t> wav = take.audio();
  ASSERT_FALSE(take.audio_chunks().empty());
  const auto offset = static_cast<size_t>(take.audio_chunks().front().first_sample);
  ASSERT_LE(offset + wav.size(), input.size());
  // Every sample of every slot's span, and the spans cover the slots' time.
  int64_t spans = 0;
  for (const auto& slot : take.slots()) spans += slot.audio_count;
  EXPECT_EQ(static_cast<int64_t>(wav.size()), spans);
  const double covered_s =
      static_cast<double>(take.slots().back().t_ns - take.slots().front().t_ns) / 1e9 + 1.0 / 60;
  EXPECT_NEAR(static_cast<double>(wav.size()), covered_s * 16000, 2 * 267.0);
  EXPECT_TRUE(
      std::equal(wav.begin(), wav.end(), input.begin() + static_cast<std::ptrdiff_t>(offset)));
  EXPECT_EQ(s.audio_gaps, 0);
}

TEST(GigE, LostPacketsNeverGiveACorruptFrameAndEveryMissingOneIsListed) {
  auto cam = test::start_fake_gige_camera(13, 50);  // 5 % of packets lost
  if (!cam) GTEST_SKIP() << "arv-fake-gv-camera-0.8 or loopback aliases (root) unavailable";
  // Small frames (14 packets), so that about half arrive whole at 5 % loss.
  auto settings = gige_settings(160, 120);
  settings.packet_resend = false;  // let the loss show as incomplete frames
  const auto dir = test::fresh_temp_dir("gige-loss") / "take";
  record(app::open_devices({"aravis:127.0.0.13"}, "none", settings, {}), dir, 180);
  capture::TakeReader take(dir);
  int64_t ok = 0, incomplete = 0;
  uint64_t first = UINT64_MAX, last = 0;
  for (const auto& f : take.frames()) {
    first = std::min(first, f.sequence);
    last = std::max(last, f.sequence);
    if (f.status == capture::FrameStatus::kOk) ++ok;
    if (f.status == capture::FrameStatus::kIncomplete) {
      ++incomplete;
      EXPECT_EQ(f.video_index, -1) << "an incomplete frame's pixels were kept";
    }
  }
  EXPECT_GT(incomplete, 0) << "5 % packet loss without resend should damage frames";
  EXPECT_GT(ok, 0);
  const capture::TakeSummary s = take.summarize();
  int64_t listed_gaps = 0;
  for (const auto& g : s.gaps) {
    if (g.kind == capture::GapKind::kIncompleteFrame || g.kind == capture::GapKind::kCameraFrames)
      listed_gaps += g.count;
  }
  // Every frame of the sequence is either kept good or listed missing.
  EXPECT_EQ(ok + listed_gaps, static_cast<int64_t>(last - first + 1));
  EXPECT_EQ(s.cameras[0].frames, ok);
  EXPECT_EQ(s.cameras[0].missing, listed_gaps);
  capture::FrameRecord rec;
  capture::Image img;
  int64_t decoded = 0;
  while (take.next_frame(0, rec, img)) {
    EXPECT_TRUE(is_fake_pattern(img)) << "frame " << rec.sequence << " kept as good is corrupt";
    ++decoded;
  }
  EXPECT_EQ(decoded, ok);
}

// The operator's exposure and gain reach a streaming GigE camera: the fake
// camera scales its pattern by 1 + gain + log10(exposure / 10 ms), so frames
// after the change carry exactly that scale.
TEST(GigE, ExposureAndGainChangeWhileStreaming) {
  auto cam = test::start_fake_gige_camera(15);
  if (!cam) GTEST_SKIP() << "arv-fake-gv-camera-0.8 or loopback aliases (root) unavailable";
  auto camera = capture::make_aravis_camera("127.0.0.15", gige_settings(160, 120));
  camera->start();
  capture::Frame f;
  const auto next_frame = [&] {
    for (int tries = 0; tries < 100; ++tries) {
      if (camera->grab(f, 200) == capture::GrabStatus::kFrame &&
          f.info.status == capture::FrameStatus::kOk)
        return true;
    }
    return false;
  };
  ASSERT_TRUE(next_frame());
  EXPECT_TRUE(is_fake_pattern(f.image));  // scale 1 at the camera's defaults
  // The camera states what it takes; the panel's sliders span it.
  const capture::ExposureGainRanges ranges = camera->exposure_gain_ranges();
  ASSERT_TRUE(ranges.exposure_us.available() && ranges.gain.available());
  EXPECT_LE(ranges.exposure_us.min, 20000);
  EXPECT_GE(ranges.exposure_us.max, 20000);
  EXPECT_LE(ranges.gain.min, 1.0);
  EXPECT_GE(ranges.gain.max, 1.0);
  EXPECT_EQ(ranges.gain_unit, "dB");
  EXPECT_EQ(camera->set_exposure_gain({20000, 1.0}), "");
  EXPECT_NEAR(camera->exposure_gain().exposure_us, 20000, 1);
  EXPECT_NEAR(camera->exposure_gain().gain, 1.0, 0.01);
  const double scale = 1 + 1.0 + std::log10(2.0);
  const auto scaled = [&](const capture::Image& img, uint64_t frame_id) {
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        const double v = static_cast<double>((x + frame_id + y) % 255) * scale;
        if (std::abs(img.row(y)[x] - std::min(255.0, std::floor(v))) > 1) return false;
      }
    }
    return true;
  };
  bool seen = false;
  for (int i = 0; i < 30 && !seen; ++i) {  // frames already queued keep the old scale
    ASSERT_TRUE(next_frame());
    seen = scaled(f.image, f.info.sequence);
  }
  EXPECT_TRUE(seen) << "no frame with the new exposure and gain";
  camera->stop();
}

TEST(GigE, PacketLossIsCountedWithResendOn) {
  // Aravis asks for lost packets again; the 0.8 fake camera does not answer
  // resend requests, so here the loss shows in Aravis's missing-packet count,
  // which reaches the take's counters, and every kept frame is still exact.
  auto cam = test::start_fake_gige_camera(16, 50);
  if (!cam) GTEST_SKIP() << "arv-fake-gv-camera-0.8 or loopback aliases (root) unavailable";
  const auto dir = test::fresh_temp_dir("gige-resend") / "take";
  record(app::open_devices({"aravis:127.0.0.16"}, "none", gige_settings(160, 120), {}), dir, 120);
  capture::TakeReader take(dir);
  uint64_t missing = 0;
  for (const auto& c : take.counters()) {
    if (c.name == "missing_packets") missing = c.value;
  }
  EXPECT_GT(missing, 0u);
  capture::FrameRecord rec;
  capture::Image img;
  int64_t good = 0;
  while (take.next_frame(0, rec, img)) {
    EXPECT_TRUE(is_fake_pattern(img));
    ++good;
  }
  EXPECT_GT(good, 10);
}

TEST(GigE, ACameraKilledMidTakeEndsItsStreamWhileTheRestContinues) {
  auto cam_a = test::start_fake_gige_camera(14);
  auto cam_b = test::start_fake_gige_camera(15);
  if (!cam_a || !cam_b)
    GTEST_SKIP() << "arv-fake-gv-camera-0.8 or loopback aliases (root) unavailable";
  const auto home = test::fresh_temp_dir("gige-kill-home");
  alsa_file_microphone(home, 10.0);
  app::SimulationOptions sim;
  sim.pace_microphone = true;
  const auto dir = test::fresh_temp_dir("gige-kill") / "take";
  bool killed = false;
  record(
      app::open_devices({"aravis:127.0.0.14", "aravis:127.0.0.15"}, "alsa:sftest", gige_settings(),
                        sim),
      dir, 360,
      [&](int64_t slots) {
        if (!killed && slots >= 90) {
          cam_b->kill(SIGKILL);  // the second camera's process dies 1.5 s in
          killed = true;
        }
      },
      "incomplete: aravis:127.0.0.15");  // kept, with where it ended, but not complete
  capture::TakeReader take(dir);
  const capture::TakeSummary s = take.summarize();
  bool ended = false;
  for (const auto& g : s.gaps) {
    if (g.kind == capture::GapKind::kDeviceEnded && g.device == 1) {
      ended = true;
      EXPECT_NE(g.reason.find("stopped or was disconnected"), std::string::npos) << g.reason;
    }
  }
  EXPECT_TRUE(ended) << "the killed camera's end is logged";
  // The other camera went on. The fake camera itself sometimes stalls for a
  // few frames under load (Aravis PR #1089): each frame it skips is listed as
  // missing, and each period it was only late for went out as the other
  // camera's frame alone, listed as unpaired. So every slot is accounted for.
  int64_t alone_1 = 0;
  for (const auto& g : s.gaps)
    if (g.kind == capture::GapKind::kUnpaired && g.device == 1) alone_1 += g.count;
  EXPECT_GE(s.cameras[0].frames, 340);
  EXPECT_GE(s.cameras[0].frames + s.cameras[0].missing + alone_1, 359);
  EXPECT_LT(s.cameras[1].frames, 130);  // the killed one stopped
  // And so did the audio: all of the take's span (6 s, more where the fake
  // camera stalled and its slots spread), without a gap.
  EXPECT_NEAR(static_cast<double>(s.audio_samples), (s.duration_s + 1.0 / 60) * 16000, 600.0);
  EXPECT_GE(s.audio_samples, 96000 - 600);
  EXPECT_EQ(s.audio_gaps, 0);
  EXPECT_EQ(s.slots, 360);
}

TEST(Recorder, KillNineLeavesATakeThatInspectOpens) {
  const auto dir = test::fresh_temp_dir("kill9") / "take";
  test::ChildProcess rec({test::speechface_binary().string(), "record", "--camera", "virtual:0",
                          "--camera", "virtual:1", "--mic", "virtual", "--seconds", "60", "--out",
                          dir.string()});
  // Wait until recording has gone on for a few seconds.
  for (int i = 0; i < 300 && !std::filesystem::exists(dir / "frames.csv"); ++i)
    std::this_thread::sleep_for(100ms);
  std::this_thread::sleep_for(3500ms);
  rec.kill(SIGKILL);
  rec.wait();
  const auto r = test::run_command(test::speechface_binary().string() + " inspect " + dir.string() +
                                   " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const capture::TakeSummary s = capture::TakeReader(dir).summarize();
  EXPECT_EQ(s.info.status, "recording");
  EXPECT_GE(s.cameras[0].frames, 120);  // ≥ 2 of the ~3.5 s survive
  EXPECT_GE(s.audio_samples, 2 * 16000);
  capture::TakeReader take(dir);
  capture::FrameRecord fr;
  capture::Image img;
  int64_t decoded = 0;
  while (take.next_frame(0, fr, img)) ++decoded;
  EXPECT_GE(decoded, 120);
}

TEST(Devices, BadDeviceNamesAreClearErrors) {
  EXPECT_THROW(app::open_devices({"bogus:1"}, "none", {}, {}), std::invalid_argument);
  EXPECT_THROW(app::open_devices({"virtual:7"}, "none", {}, {{"a"}}), std::invalid_argument);
  auto d = app::open_devices({"aravis:192.0.2.99"}, "none", {}, {});  // TEST-NET: nobody there
  try {
    d.cameras[0]->start();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the camera"), std::string::npos) << e.what();
  }
  auto m = app::open_devices({"virtual:0"}, "alsa:no_such_pcm", {}, {{"Hello."}});
  try {
    m.microphone->start();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the capture device"), std::string::npos)
        << e.what();
  }
}

// The live demo's audio out: silence written first must delay what follows by
// its own length, so the device plays as soon as anything is written, not
// once its buffer (60 ms) is full. (ALSA's null device: it plays at once.)
TEST(AlsaPlayback, PlaysFromTheFirstSamplesWritten) {
  capture::AlsaPlayback out("null", 16000);
  EXPECT_FALSE(out.running());
  const std::vector<int16_t> silence(400, 0);  // 25 ms: less than the buffer
  ASSERT_TRUE(out.write(silence.data(), silence.size()));
  EXPECT_TRUE(out.running());
  EXPECT_EQ(out.underruns(), 0u);
  try {
    capture::AlsaPlayback none("no_such_pcm", 16000);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("alsa:no_such_pcm: no audio output"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace speechface
