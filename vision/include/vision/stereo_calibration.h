// Stereo calibration with radial lens distortion (§3.2; the paper used Tsai's
// method with a prism target). Two ways in:
//   - chessboard pairs (OpenCV corner detection, per-camera calibration as the
//     start, then joint stereo refinement of both cameras and their pose);
//   - a known non-planar 3D target (the paper's prism with fiducials): a DLT
//     per camera gives the start, then the same joint refinement.
// The result holds intrinsics, distortion, the right camera's pose in the left
// camera's frame, the image size, the RMS reprojection error and the mean
// epipolar error, and is saved as YAML.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "capture/frame.h"
#include "vision/geometry.h"

namespace speechface::vision {

struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  // OpenCV order: k1 k2 p1 p2 k3 k4 k5 k6 (k radial, p tangential).
  std::array<double, 8> distortion{};
};

struct StereoCalibration {
  CameraIntrinsics left;
  CameraIntrinsics right;
  Rigid3 right_from_left;  // translation in the target's units (mm)
  double rms_px = 0;       // RMS reprojection error over both views
  double epipolar_px = 0;  // mean over points of the two point-to-epiline distances
  int pairs_used = 0;

  // YAML (OpenCV FileStorage). load() throws naming the file and the field.
  void save(const std::filesystem::path& path) const;
  static StereoCalibration load(const std::filesystem::path& path);
  // Throws when frames of this size do not match the calibration.
  void check_image_size(int width, int height) const;
};

struct DistortionModel {
  int radial = 3;           // k1..k3
  bool tangential = false;  // p1, p2
};

struct ChessboardOptions {
  int inner_cols = 9;  // inner corners along a row
  int inner_rows = 6;
  double square_mm = 1.0;
  DistortionModel model;
};

struct ChessboardReport {
  StereoCalibration calibration;
  std::vector<std::string> used;      // left image of each pair used
  std::vector<std::string> rejected;  // "<left image>: <reason>"
};

// Whether the whole board (its inner_cols × inner_rows inner corners) is seen
// in `image`: what a captured calibration pair must show in both views.
bool chessboard_visible(const capture::Image& image, const ChessboardOptions& board);

// Pairs are matched by position in the two lists. Throws when fewer than three
// pairs show the whole board in both views, or the images differ in size.
ChessboardReport calibrate_from_chessboards(const std::vector<std::filesystem::path>& left,
                                            const std::vector<std::filesystem::path>& right,
                                            const ChessboardOptions& options);

// One view of a known 3D target: the target's points and where each appears.
struct TargetView {
  std::vector<Vec3> points_mm;
  std::vector<Vec2> left_px;
  std::vector<Vec2> right_px;
};

// From one or more views of a non-planar target (at least 6 points each).
StereoCalibration calibrate_from_target(const std::vector<TargetView>& views, int width, int height,
                                        const DistortionModel& model = {});

}  // namespace speechface::vision
