// Projection and triangulation with a stereo calibration. Reentrant.
#pragma once

#include <vector>

#include "vision/geometry.h"
#include "vision/stereo_calibration.h"

namespace speechface::vision {

// Pixel of a point given in the camera's frame, lens distortion included.
Vec2 project(const CameraIntrinsics& camera, const Vec3& point_in_cam);
// Many points in one call (a single OpenCV call is ~100 µs whatever its size).
std::vector<Vec2> project(const CameraIntrinsics& camera, const std::vector<Vec3>& points_in_cam);

// The ray through a pixel, lens distortion removed: its direction in the
// camera's frame, scaled to z = 1.
Vec3 viewing_ray(const CameraIntrinsics& camera, const Vec2& px);

struct Triangulation {
  Vec3 point_in_left_cam;
  double residual_px = 0;  // RMS over the two views of the reprojection distance
};

// The 3D point seen at `left_px` and `right_px` (DLT on undistorted points,
// then Gauss-Newton on the reprojection error).
Triangulation triangulate(const StereoCalibration& calib, const Vec2& left_px,
                          const Vec2& right_px);
// The same for many points at once (one OpenCV call per step for all of them).
std::vector<Triangulation> triangulate(const StereoCalibration& calib,
                                       const std::vector<Vec2>& left_px,
                                       const std::vector<Vec2>& right_px);

// Where a point seen at `px` in camera `from` (0 left, 1 right) can be in the
// other camera: its epipolar line, bent by the other lens' distortion, as
// points from near to far along the ray (`near_mm` to `far_mm`, evenly in the
// image), those inside the other camera's picture only.
std::vector<Vec2> epipolar_curve(const StereoCalibration& calib, int from, const Vec2& px,
                                 double near_mm = 150, double far_mm = 5000, int points = 48);

}  // namespace speechface::vision
