// The virtual rig's held chessboard: drawn where its corners truly are, and
// calibrating the rig from it recovers the rig's own cameras.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "test_paths.h"
#include "vision/marker_set.h"
#include "vision/stereo_calibration.h"
#include "vision/virtual_rig.h"

namespace speechface::vision {
namespace {

cv::Mat grey_of(const capture::Image& img) {
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.pixels.data()));
  cv::Mat g;
  cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
  return g;
}

const VirtualRig& rig() {
  static const VirtualRig r(MarkerSet::load(test::assets_dir() / "markers/mpeg4_27.csv"));
  return r;
}

TEST(VirtualChessboard, CornersAreDrawnWhereTheyProject) {
  double worst = 0;
  int found = 0;
  for (double t : {0.0, 2.5, 5.0, 7.5, 10.0, 12.5}) {
    RigState s;
    s.t_s = t;
    s.chessboard = waved_chessboard(t);
    for (int cam = 0; cam < 2; ++cam) {
      const cv::Mat g = grey_of(rig().render(cam, s, static_cast<uint64_t>(t * 60)));
      std::vector<cv::Point2f> corners;
      if (!cv::findChessboardCorners(g, cv::Size(9, 6), corners,
                                     cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
        continue;
      cv::cornerSubPix(g, corners, cv::Size(5, 5), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 40, 1e-3));
      ++found;
      const std::vector<Vec2> truth = rig().chessboard_corners(cam, *s.chessboard);
      ASSERT_EQ(truth.size(), corners.size());
      // OpenCV may number the corners from either end of the board.
      const bool reversed =
          std::hypot(corners[0].x - truth.back().x, corners[0].y - truth.back().y) <
          std::hypot(corners[0].x - truth[0].x, corners[0].y - truth[0].y);
      for (size_t i = 0; i < truth.size(); ++i) {
        const Vec2& want = truth[reversed ? truth.size() - 1 - i : i];
        worst = std::max(worst, std::hypot(corners[i].x - want.x, corners[i].y - want.y));
      }
    }
  }
  EXPECT_GE(found, 10) << "of 12 views, the board was found in only " << found;
  EXPECT_LT(worst, 0.3) << "px between a detected corner and its true projection";
}

TEST(VirtualChessboard, CalibratingTheRigRecoversItsCameras) {
  const auto dir = test::fresh_temp_dir("virtual-chessboard");
  std::vector<std::filesystem::path> left, right;
  for (int i = 0; i < 14; ++i) {
    const double t = 1.3 * i;
    RigState s;
    s.t_s = t;
    s.chessboard = waved_chessboard(t);
    for (int cam = 0; cam < 2; ++cam) {
      const auto path = dir / ((cam == 0 ? "left" : "right") + std::to_string(i) + ".png");
      cv::imwrite(path.string(), grey_of(rig().render(cam, s, static_cast<uint64_t>(i))));
      (cam == 0 ? left : right).push_back(path);
    }
  }
  const ChessboardReport r = calibrate_from_chessboards(left, right, {9, 6, 15.0, {}});
  const StereoCalibration& got = r.calibration;
  const StereoCalibration& truth = rig().calibration();
  EXPECT_GE(got.pairs_used, 10);
  EXPECT_LT(got.rms_px, 0.3);
  EXPECT_LT(got.epipolar_px, 0.3);
  for (int cam = 0; cam < 2; ++cam) {
    const CameraIntrinsics& g = cam == 0 ? got.left : got.right;
    const CameraIntrinsics& w = cam == 0 ? truth.left : truth.right;
    EXPECT_NEAR(g.fx, w.fx, 0.01 * w.fx) << "camera " << cam;
    EXPECT_NEAR(g.fy, w.fy, 0.01 * w.fy) << "camera " << cam;
    EXPECT_NEAR(g.cx, w.cx, 6.0) << "camera " << cam;
    EXPECT_NEAR(g.cy, w.cy, 6.0) << "camera " << cam;
    EXPECT_NEAR(g.distortion[0], w.distortion[0], 0.03) << "k1 of camera " << cam;
  }
  const Vec3 tg = got.right_from_left.t, tw = truth.right_from_left.t;
  EXPECT_NEAR(tg.norm(), tw.norm(), 1.0) << "baseline, mm";
  EXPECT_LT((tg - tw).norm(), 3.0);
}

}  // namespace
}  // namespace speechface::vision
