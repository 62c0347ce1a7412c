// Conversions between vision's plain types and OpenCV's (private to vision).
#pragma once

#include <opencv2/core.hpp>

#include "vision/geometry.h"
#include "vision/stereo_calibration.h"

namespace speechface::vision::detail {

inline cv::Matx33d to_cv(const Mat3& m) {
  return {m.m[0][0], m.m[0][1], m.m[0][2], m.m[1][0], m.m[1][1],
          m.m[1][2], m.m[2][0], m.m[2][1], m.m[2][2]};
}
inline Mat3 from_cv(const cv::Matx33d& c) {
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[i][j] = c(i, j);
  return m;
}
inline cv::Matx33d camera_matrix(const CameraIntrinsics& c) {
  return {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1};
}
inline cv::Mat distortion(const CameraIntrinsics& c) {
  return cv::Mat(1, 8, CV_64F, const_cast<double*>(c.distortion.data())).clone();
}
inline CameraIntrinsics intrinsics(const cv::Mat& K, const cv::Mat& D, cv::Size size) {
  CameraIntrinsics c;
  c.width = size.width;
  c.height = size.height;
  c.fx = K.at<double>(0, 0);
  c.fy = K.at<double>(1, 1);
  c.cx = K.at<double>(0, 2);
  c.cy = K.at<double>(1, 2);
  for (int i = 0; i < std::min<int>(8, static_cast<int>(D.total())); ++i) {
    c.distortion[static_cast<size_t>(i)] = D.at<double>(i);
  }
  return c;
}

}  // namespace speechface::vision::detail
