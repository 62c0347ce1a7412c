#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "opencv_stereo_calib_reference.h"
#include "test_paths.h"
#include "vision/stereo_calibration.h"
#include "vision/stereo_geometry.h"
#include "vision/virtual_rig.h"

namespace speechface::vision {
namespace {

std::vector<std::filesystem::path> stereo_images(const std::filesystem::path& dir,
                                                 const char* side) {
  std::vector<std::filesystem::path> out;
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
    char name[32];
    std::snprintf(name, sizeof name, "%s%02d.jpg", side, i);
    out.push_back(dir / name);
  }
  return out;
}

TEST(Calibration, ChessboardsNoWorseThanOpenCVsStereoCalibSample) {
  SPEECHFACE_REQUIRE_SHARED(dir, "opencv-stereo");
  const auto left = stereo_images(dir, "left"), right = stereo_images(dir, "right");
  const test::ReferenceCalibration sample =
      test::opencv_stereo_calib_sample(left, right, 9, 6, 1.0);
  const ChessboardReport ours = calibrate_from_chessboards(left, right, {9, 6, 1.0, {}});
  EXPECT_EQ(ours.calibration.pairs_used, 13);
  EXPECT_EQ(sample.pairs_used, 13);
  EXPECT_LE(ours.calibration.rms_px, sample.rms_px);
  EXPECT_LE(ours.calibration.epipolar_px, sample.epipolar_px);
  std::printf(
      "13 pairs: ours rms %.4f px, epipolar %.4f px; OpenCV sample rms %.4f, epipolar %.4f\n",
      ours.calibration.rms_px, ours.calibration.epipolar_px, sample.rms_px, sample.epipolar_px);
  // A 640×480 camera with ~530 px focal length, the right one to the side.
  EXPECT_NEAR(ours.calibration.left.fx, 535, 30);
  EXPECT_GT(std::abs(ours.calibration.right_from_left.t.x), 2.0);  // squares
}

TEST(Calibration, TooFewBoardsIsAClearError) {
  SPEECHFACE_REQUIRE_SHARED(dir, "opencv-stereo");
  auto left = stereo_images(dir, "left"), right = stereo_images(dir, "right");
  left.resize(2);
  right.resize(2);
  try {
    calibrate_from_chessboards(left, right, {});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 pairs"), std::string::npos) << e.what();
  }
  // A wrong board size finds nothing and says so per image.
  try {
    calibrate_from_chessboards(stereo_images(dir, "left"), stereo_images(dir, "right"),
                               {7, 7, 1, {}});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no 7x7 board found"), std::string::npos) << e.what();
  }
  EXPECT_THROW(calibrate_from_chessboards(left, {}, {}), std::invalid_argument);
}

TEST(Calibration, KnownThreeDTargetRecoversTheCameras) {
  // The paper's prism: fiducials on three faces of a non-planar target, seen by
  // the virtual rig's known cameras in a few poses.
  const VirtualRig rig(MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv"));
  const StereoCalibration& truth = rig.calibration();
  std::vector<Vec3> prism;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      prism.push_back({-60.0 + 30 * i, -60.0 + 30 * j, 0});  // front face
      prism.push_back({-60.0 + 30 * i, 60, 10.0 + 25 * j});  // top face, slanted back
      prism.push_back({60, -60.0 + 30 * i, 10.0 + 25 * j});  // side face
    }
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<TargetView> views;
  for (int pose = 0; pose < 4; ++pose) {
    const Rigid3 cam_from_target{
        Mat3::rotation({0.15 * (pose - 1.5), 0.2 * (pose % 2) - 0.1, 0.05 * pose}),
        {60.0 + 10 * pose, -5.0 * pose, 520.0 + 20 * pose}};
    TargetView v;
    for (const Vec3& p : prism) {
      const Vec3 in_left = cam_from_target * p;
      const Vec2 l = project(truth.left, in_left),
                 r = project(truth.right, truth.right_from_left * in_left);
      v.points_mm.push_back(p);
      v.left_px.push_back({l.x + noise(rng), l.y + noise(rng)});
      v.right_px.push_back({r.x + noise(rng), r.y + noise(rng)});
    }
    views.push_back(v);
  }
  const StereoCalibration c = calibrate_from_target(views, 648, 484, {2, false});
  EXPECT_NEAR(c.left.fx, truth.left.fx, 5.0);
  EXPECT_NEAR(c.right.fy, truth.right.fy, 5.0);
  EXPECT_NEAR(c.left.cx, truth.left.cx, 5.0);
  EXPECT_NEAR(c.left.distortion[0], truth.left.distortion[0], 0.02);
  EXPECT_NEAR(c.right_from_left.t.norm(), truth.right_from_left.t.norm(), 1.0);  // 120 mm baseline
  EXPECT_LT(c.rms_px, 0.2);
}

TEST(Calibration, FileRoundTripAndBadFiles) {
  const VirtualRig rig(MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv"));
  const auto dir = test::fresh_temp_dir("calib");
  StereoCalibration c = rig.calibration();
  c.rms_px = 0.25;
  c.save(dir / "c.yml");
  const StereoCalibration back = StereoCalibration::load(dir / "c.yml");
  EXPECT_DOUBLE_EQ(back.left.fx, c.left.fx);
  EXPECT_DOUBLE_EQ(back.right.distortion[1], c.right.distortion[1]);
  EXPECT_DOUBLE_EQ(back.right_from_left.t.x, c.right_from_left.t.x);
  EXPECT_DOUBLE_EQ(back.right_from_left.R.m[0][2], c.right_from_left.R.m[0][2]);
  EXPECT_DOUBLE_EQ(back.rms_px, 0.25);
  EXPECT_NO_THROW(back.check_image_size(648, 484));
  EXPECT_THROW(back.check_image_size(640, 480), std::runtime_error);

  {
    // A good file with K_left cut short.
    std::string text = test::read_text(dir / "c.yml");
    const auto k = text.find("K_left");
    text = text.substr(0, k) + "K_left: [1, 2]\n" + text.substr(text.find("D_left"));
    std::ofstream(dir / "broken.yml") << text;
  }
  try {
    StereoCalibration::load(dir / "broken.yml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("K_left"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "garbage.yml") << "\x01\x02 not yaml {{{";
  EXPECT_THROW(StereoCalibration::load(dir / "garbage.yml"), std::runtime_error);
  EXPECT_THROW(StereoCalibration::load(dir / "absent.yml"), std::runtime_error);
}

TEST(Triangulation, ExactPointsComeBackExactly) {
  const VirtualRig rig(MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv"));
  const StereoCalibration& c = rig.calibration();
  for (const Vec3 p : {Vec3{0, 0, 500}, Vec3{40, -30, 480}, Vec3{-70, 90, 560}}) {
    const Triangulation t =
        triangulate(c, project(c.left, p), project(c.right, c.right_from_left * p));
    EXPECT_NEAR((t.point_in_left_cam - p).norm(), 0.0, 1e-3);
    EXPECT_LT(t.residual_px, 1e-3);
  }
}

// The least distance from q to the polyline through `curve`.
double distance_to_curve(const std::vector<Vec2>& curve, const Vec2& q) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < curve.size(); ++i) {
    const Vec2 a = curve[i], b = curve[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t =
        std::clamp(((q.x - a.x) * dx + (q.y - a.y) * dy) / (dx * dx + dy * dy + 1e-12), 0.0, 1.0);
    best = std::min(best, std::hypot(a.x + t * dx - q.x, a.y + t * dy - q.y));
  }
  return best;
}

// The curve the panel draws to help find a marker in the second view: a point
// seen in one camera is on it in the other (the lens' distortion included), at
// any depth, and a point 8 mm above it is not.
TEST(Triangulation, APointIsOnTheEpipolarCurveOfItsImageInTheOtherCamera) {
  const VirtualRig rig(MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv"));
  const StereoCalibration& c = rig.calibration();
  ASSERT_NE(c.left.distortion[0], 0.0);  // a bent curve, not a straight line
  for (const Vec3 p :
       {Vec3{0, 0, 500}, Vec3{60, -50, 450}, Vec3{-80, 70, 700}, Vec3{20, 10, 300}}) {
    const Vec3 above{p.x, p.y - 8, p.z};
    const Vec2 l = project(c.left, p), r = project(c.right, c.right_from_left * p);
    const std::vector<Vec2> in_right = epipolar_curve(c, 0, l);
    ASSERT_GE(in_right.size(), 10u);
    EXPECT_LT(distance_to_curve(in_right, r), 0.3) << p.x << " " << p.y << " " << p.z;
    EXPECT_GT(distance_to_curve(in_right, project(c.right, c.right_from_left * above)), 3.0);
    const std::vector<Vec2> in_left = epipolar_curve(c, 1, r);
    ASSERT_GE(in_left.size(), 10u);
    EXPECT_LT(distance_to_curve(in_left, l), 0.3) << p.x << " " << p.y << " " << p.z;
    EXPECT_GT(distance_to_curve(in_left, project(c.left, above)), 3.0);
    for (const Vec2& q : in_right) {  // inside the picture
      EXPECT_GE(q.x, 0);
      EXPECT_LT(q.x, c.right.width);
      EXPECT_GE(q.y, 0);
      EXPECT_LT(q.y, c.right.height);
    }
  }
  EXPECT_THROW(epipolar_curve(c, 2, {0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace speechface::vision
