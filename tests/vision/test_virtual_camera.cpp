// The virtual rig's cameras as capture::Camera: exposure and gain act on the
// picture as on a sensor, and values out of range are refused with the range.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "test_paths.h"
#include "vision/virtual_camera.h"

namespace speechface::vision {
namespace {

capture::Image frame(VirtualCamera& cam) {
  capture::Frame f;
  EXPECT_EQ(cam.grab(f, 100), capture::GrabStatus::kFrame);
  return f.image;
}

TEST(VirtualCamera, ExposureAndGainScaleThePicture) {
  auto rig = std::make_shared<const VirtualRig>(
      MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv"));
  capture::CameraSettings settings;
  settings.realtime = false;
  // Two cameras from one epoch: the same frame index shows the same thing.
  auto epoch = std::make_shared<std::atomic<int64_t>>(0);
  const auto still = [](double) { return RigState{}; };
  VirtualCamera plain(rig, 0, still, epoch, settings), bright(rig, 0, still, epoch, settings);
  plain.start();
  bright.start();
  EXPECT_EQ(plain.exposure_gain().exposure_us, VirtualCamera::kNominalExposureUs);
  EXPECT_EQ(plain.exposure_gain().gain, 0.0);
  // Half the exposure and +6.02 dB: the same picture, to rounding.
  ASSERT_EQ(bright.set_exposure_gain({VirtualCamera::kNominalExposureUs / 2, 20 * std::log10(2.0)}),
            "");
  const capture::Image a = frame(plain), b = frame(bright);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  int worst = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
  EXPECT_LE(worst, 1);
  // Twice the exposure: twice as bright where it does not saturate.
  ASSERT_EQ(bright.set_exposure_gain({VirtualCamera::kNominalExposureUs * 2, 0}), "");
  const capture::Image a2 = frame(plain), c = frame(bright);
  int checked = 0;
  for (size_t i = 0; i < a2.pixels.size(); ++i) {
    if (2 * a2.pixels[i] > 256) {
      EXPECT_EQ(c.pixels[i], 255);  // saturated
    } else {
      EXPECT_NEAR(c.pixels[i], 2 * a2.pixels[i], 1);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  // Out of range: refused, with the range; the setting stays.
  EXPECT_NE(bright.set_exposure_gain({20000, -1}).find("one frame period"), std::string::npos);
  EXPECT_NE(bright.set_exposure_gain({-1, 30}).find("0 to 24 dB"), std::string::npos);
  EXPECT_EQ(bright.exposure_gain().exposure_us, VirtualCamera::kNominalExposureUs * 2);
}

// Running free at 60 fps: a pause shorter than its 16 stream buffers loses
// nothing (the waiting frames come at once); a longer one loses the frames
// beyond them, each counted and seen as a jump of the sequence.
TEST(VirtualCamera, FramesNobodyGrabbedWaitInItsBuffersAndBeyondThemAreCounted) {
  auto rig = std::make_shared<const VirtualRig>(
      MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv"));
  capture::CameraSettings settings;  // realtime, 60 fps, 16 buffers
  ASSERT_EQ(settings.buffers, 16);
  const auto still = [](double) { return RigState{}; };
  VirtualCamera cam(rig, 0, still, nullptr, settings);
  cam.start();
  capture::Frame f;
  ASSERT_EQ(cam.grab(f, 100), capture::GrabStatus::kFrame);
  EXPECT_EQ(f.info.sequence, 0u);
  // 6 periods: nothing lost (a rule of "3 periods late and gone" lost 5).
  std::this_thread::sleep_for(std::chrono::microseconds(6 * 16667));
  for (uint64_t k = 1; k <= 8; ++k) {
    ASSERT_EQ(cam.grab(f, 100), capture::GrabStatus::kFrame);
    EXPECT_EQ(f.info.sequence, k);
  }
  EXPECT_EQ(cam.counters().underruns, 0u);
  // 40 periods: more than the buffers hold.
  std::this_thread::sleep_for(std::chrono::microseconds(40 * 16667));
  ASSERT_EQ(cam.grab(f, 100), capture::GrabStatus::kFrame);
  EXPECT_GE(f.info.sequence, 9u + 40u - 1u);
  EXPECT_EQ(cam.counters().underruns, f.info.sequence - 9) << "the frames skipped, counted";
  cam.stop();
}

}  // namespace
}  // namespace speechface::vision
