// Takes on disk: round trip, damage, crash safety, full disk.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <random>
#include <thread>

#include "capture/replay_camera.h"
#include "capture/take.h"
#include "test_paths.h"

namespace speechface::capture {
namespace {

TakeInfo info_for(int cameras, PixelFormat f, const std::string& codec = "ffvhuff") {
  TakeInfo info;
  info.speaker = "test";
  info.sentence = "Pizzerias are convenient for a quick lunch.";
  info.repetition = 2;
  for (int c = 0; c < cameras; ++c)
    info.cameras.push_back({"test:" + std::to_string(c), 64, 48, f, 60.0});
  info.microphone = {"test:mic", 16000};
  info.video_codec = codec;
  return info;
}

Frame frame_of(int camera, uint64_t seq, PixelFormat f, unsigned seed) {
  Frame fr;
  fr.info = {camera, seq, static_cast<int64_t>(seq) * 16'666'667, -1, FrameStatus::kOk};
  fr.image = Image(64, 48, f);
  std::mt19937 rng(seed);
  for (auto& p : fr.image.pixels) p = static_cast<uint8_t>(rng());
  return fr;
}

void write_take(const std::filesystem::path& dir, PixelFormat f, int frames,
                const std::string& codec = "ffvhuff") {
  TakeWriter w(dir, info_for(2, f, codec));
  for (int k = 0; k < frames; ++k) {
    for (int c = 0; c < 2; ++c)
      w.write_frame(frame_of(c, static_cast<uint64_t>(k), f, static_cast<unsigned>(k * 2 + c)));
    std::vector<int16_t> a(267);
    for (size_t i = 0; i < a.size(); ++i)
      a[i] = static_cast<int16_t>(k * 1000 + static_cast<int>(i));
    w.write_audio(k * 267, k * 267 * 62'500, a);  // 62.5 µs a sample: exactly 16 kHz
    SlotRecord s;
    s.slot = k;
    s.t_ns = k * 16'666'667;
    s.sequence[0] = s.sequence[1] = k;
    s.audio_first = k * 267;
    s.audio_count = 267;
    w.write_slot(s);
  }
  w.write_gap({GapKind::kCameraFrames, 1, 5, 6, 2, "sequence jumped, with a comma"});
  w.finish("complete", {{"test:0", "completed", static_cast<uint64_t>(frames)}});
}

class TakeRoundTrip : public ::testing::TestWithParam<std::tuple<PixelFormat, std::string>> {};

TEST_P(TakeRoundTrip, FramesAudioAndIndexComeBackExactly) {
  const auto [format, codec] = GetParam();
  const auto dir = test::fresh_temp_dir("take") / "t";
  write_take(dir, format, 20, codec);
  TakeReader r(dir);
  EXPECT_EQ(r.info().status, "complete");
  EXPECT_EQ(r.info().sentence, "Pizzerias are convenient for a quick lunch.");
  EXPECT_EQ(r.info().repetition, 2);
  EXPECT_EQ(r.frames().size(), 40u);
  EXPECT_EQ(r.slots().size(), 20u);
  ASSERT_EQ(r.gaps().size(), 1u);
  EXPECT_EQ(r.gaps()[0].reason, "sequence jumped; with a comma");
  for (int c = 0; c < 2; ++c) {
    FrameRecord rec;
    Image img;
    int n = 0;
    while (r.next_frame(c, rec, img)) {
      EXPECT_EQ(img.pixels,
                frame_of(c, rec.sequence, format, static_cast<unsigned>(rec.sequence * 2 + c))
                    .image.pixels);
      ++n;
    }
    EXPECT_EQ(n, 20);
  }
  const std::vector<int16_t> audio = r.audio();
  ASSERT_EQ(audio.size(), 20u * 267u);
  EXPECT_EQ(audio[267 * 3 + 5], 3005);
  const TakeSummary s = r.summarize();
  EXPECT_EQ(s.cameras[0].frames, 20);
  EXPECT_EQ(s.cameras[1].missing, 2);
  EXPECT_EQ(s.pairs, 20);
  EXPECT_EQ(s.audio_samples, 20 * 267);
  EXPECT_NEAR(s.audio_drift_ppm, 0.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(
    Formats, TakeRoundTrip,
    ::testing::Combine(::testing::Values(PixelFormat::kMono8, PixelFormat::kRgb8),
                       ::testing::Values(std::string("ffvhuff"), std::string("ffv1"))));

std::string open_error(const std::filesystem::path& dir) {
  try {
    TakeReader r(dir);
    FrameRecord rec;
    Image img;
    for (int c = 0; c < 2; ++c) {
      while (r.next_frame(c, rec, img)) {
      }
    }
    r.audio();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Replay, AsFastAsPossibleGivesEveryFrameExactly) {
  const auto dir = test::fresh_temp_dir("replay-fast") / "t";
  write_take(dir, PixelFormat::kMono8, 20);
  CameraSettings fast;
  fast.realtime = false;
  for (int c = 0; c < 2; ++c) {
    ReplayCamera cam(dir, c, fast);
    cam.start();
    EXPECT_EQ(cam.description().width, 64);
    EXPECT_EQ(cam.description().id, "replay:" + dir.string() + ":" + std::to_string(c));
    Frame f;
    int n = 0;
    GrabStatus st;
    while ((st = cam.grab(f, 100)) == GrabStatus::kFrame) {
      const Frame want = frame_of(c, static_cast<uint64_t>(n), PixelFormat::kMono8,
                                  static_cast<unsigned>(n * 2 + c));
      EXPECT_EQ(f.image.pixels, want.image.pixels) << "camera " << c << " frame " << n;
      EXPECT_EQ(f.info.sequence, static_cast<uint64_t>(n));
      EXPECT_EQ(f.info.device_t_ns, want.info.t_ns);  // the recorded capture time
      ++n;
    }
    EXPECT_EQ(st, GrabStatus::kEnded);
    EXPECT_EQ(n, 20);
    EXPECT_EQ(cam.counters().completed, 20u);
  }
}

TEST(Replay, AtItsOwnTimingKeepsTheRecordedSpacing) {
  const auto dir = test::fresh_temp_dir("replay-timed") / "t";
  write_take(dir, PixelFormat::kMono8, 12);
  ReplayCamera cam(dir, 0, CameraSettings{});
  cam.start();
  Frame f;
  std::vector<int64_t> t;
  while (cam.grab(f, 100) == GrabStatus::kFrame) t.push_back(f.info.t_ns);
  ASSERT_EQ(t.size(), 12u);
  // 11 recorded intervals of 1/60 s: the replay takes at least that long.
  EXPECT_GE(t.back() - t.front(), 11 * 16'666'667 - 1'000'000);
}

TEST(Replay, AMissingTakeOrCameraIsAClearError) {
  const auto dir = test::fresh_temp_dir("replay-bad");
  ReplayCamera none(dir / "nope", 0, CameraSettings{});
  EXPECT_THROW(none.start(), std::runtime_error);
  write_take(dir / "t", PixelFormat::kMono8, 2);
  ReplayCamera third(dir / "t", 2, CameraSettings{});
  try {
    third.start();
    ADD_FAILURE() << "camera 2 of a two-camera take opened";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has no camera 2"), std::string::npos) << e.what();
  }
}

TEST(TakeDamage, BrokenFilesGetClearErrors) {
  const auto root = test::fresh_temp_dir("take-damage");
  auto fresh = [&](const std::string& name) {
    const auto d = root / name;
    write_take(d, PixelFormat::kRgb8, 10);
    return d;
  };
  auto d = fresh("nojson");
  std::filesystem::remove(d / "take.json");
  EXPECT_NE(open_error(d).find("take.json: missing"), std::string::npos);
  d = fresh("badjson");
  std::ofstream(d / "take.json") << "{\"format\": \"speechface-take-1\", \"cameras\": 3";
  EXPECT_NE(open_error(d).find("malformed JSON"), std::string::npos);
  d = fresh("foreign");
  std::ofstream(d / "take.json") << "{\"format\": \"something-else\"}";
  EXPECT_NE(open_error(d).find("not a speechface take"), std::string::npos);
  d = fresh("noframes");
  std::filesystem::remove(d / "frames.csv");
  EXPECT_NE(open_error(d).find("frames.csv: missing"), std::string::npos);
  d = fresh("badframes");
  std::ofstream(d / "frames.csv", std::ios::app) << "0,99,zz,0,ok,10,0\n";
  EXPECT_NE(open_error(d).find("'zz' is not an integer"), std::string::npos);
  d = fresh("badstatus");
  std::ofstream(d / "frames.csv", std::ios::app) << "0,99,1,0,weird,-1,0\n";
  EXPECT_NE(open_error(d).find("unknown frame status 'weird'"), std::string::npos);
  d = fresh("novideo");
  std::filesystem::remove(d / "cam1.mkv");
  EXPECT_NE(open_error(d).find("no such video"), std::string::npos);
  d = fresh("garbagevideo");
  std::ofstream(d / "cam0.mkv", std::ios::trunc) << "this is not matroska at all";
  EXPECT_NE(open_error(d).find("cam0.mkv"), std::string::npos);
  d = fresh("flipped");
  {
    // Flip bytes in the middle of the video: the CRC finds it.
    std::fstream f(d / "cam0.mkv", std::ios::in | std::ios::out | std::ios::binary);
    const auto size = static_cast<std::streamoff>(std::filesystem::file_size(d / "cam0.mkv"));
    for (std::streamoff off = size / 2; off < size / 2 + 64; ++off) {
      f.seekp(off);
      f.put('\x5a');
    }
  }
  const std::string e = open_error(d);
  EXPECT_TRUE(e.find("damaged") != std::string::npos || e.find("cam0.mkv") != std::string::npos)
      << e;
  EXPECT_NE(open_error(root / "absent").find("not a take directory"), std::string::npos);
}

TEST(TakeDamage, ACrashCutLastLineIsIgnored) {
  const auto d = test::fresh_temp_dir("take-cut") / "t";
  write_take(d, PixelFormat::kMono8, 10);
  std::ofstream(d / "frames.csv", std::ios::app) << "1,10,1666";  // no newline: cut mid-line
  TakeReader r(d);
  EXPECT_EQ(r.frames().size(), 20u);
}

TEST(TakeWriterTest, RefusesANonEmptyDirectory) {
  const auto d = test::fresh_temp_dir("take-nonempty");
  std::ofstream(d / "x") << "1";
  EXPECT_THROW(TakeWriter(d, info_for(1, PixelFormat::kMono8)), std::runtime_error);
}

TEST(TakeCrash, KillNineLeavesATakeThatOpens) {
  const auto d = test::fresh_temp_dir("take-kill9") / "t";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Write 60 frames a second, flushing once a second, until killed.
    TakeWriter w(d, info_for(2, PixelFormat::kRgb8));
    for (int k = 0;; ++k) {
      for (int c = 0; c < 2; ++c)
        w.write_frame(frame_of(c, static_cast<uint64_t>(k), PixelFormat::kRgb8,
                               static_cast<unsigned>(k * 2 + c)));
      std::vector<int16_t> a(267, static_cast<int16_t>(k));
      w.write_audio(k * 267, 0, a);
      if (k % 60 == 59) w.flush();
      std::this_thread::sleep_for(std::chrono::microseconds(16667));
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(2600));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  TakeReader r(d);
  EXPECT_EQ(r.info().status, "recording");  // never finished
  int decoded = 0;
  FrameRecord rec;
  Image img;
  while (r.next_frame(0, rec, img)) {
    EXPECT_EQ(img.pixels,
              frame_of(0, rec.sequence, PixelFormat::kRgb8, static_cast<unsigned>(rec.sequence * 2))
                  .image.pixels);
    ++decoded;
  }
  // About 2.6 s were written; at most the last second may be lost.
  EXPECT_GE(decoded, 60) << "frames decodable after kill -9";
  EXPECT_GE(r.audio().size(), 60u * 267u);
}

TEST(TakeDiskFull, StopsWithAClearMessageAndStaysReadable) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
  const auto mnt = test::fresh_temp_dir("take-full");
  if (mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=3m") != 0)
    GTEST_SKIP() << "cannot mount tmpfs here";
  std::string error;
  {
    TakeWriter w(mnt / "t", info_for(2, PixelFormat::kRgb8));
    try {
      for (int k = 0; k < 10000; ++k) {
        for (int c = 0; c < 2; ++c)
          w.write_frame(
              frame_of(c, static_cast<uint64_t>(k), PixelFormat::kRgb8, static_cast<unsigned>(k)));
        if (k % 10 == 9) w.flush();
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
    try {
      w.finish("stopped: disk full", {});
    } catch (const std::exception&) {
    }
  }
  EXPECT_NE(error.find("disk is full"), std::string::npos) << error;
  // What was written stays readable.
  std::string open_err;
  size_t frames = 0;
  try {
    TakeReader r(mnt / "t");
    FrameRecord rec;
    Image img;
    while (r.next_frame(0, rec, img)) ++frames;
  } catch (const std::exception& e) {
    open_err = e.what();
  }
  umount(mnt.c_str());
  EXPECT_EQ(open_err, "");
  EXPECT_GT(frames, 5u);
}

}  // namespace
}  // namespace speechface::capture
