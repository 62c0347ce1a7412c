#include "opencv_stereo_calib_reference.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace speechface::test {

ReferenceCalibration opencv_stereo_calib_sample(const std::vector<std::filesystem::path>& left,
                                                const std::vector<std::filesystem::path>& right,
                                                int inner_cols, int inner_rows, double square) {
  const cv::Size board(inner_cols, inner_rows);
  std::vector<std::vector<cv::Point2f>> pts[2];
  cv::Size size;
  for (size_t i = 0; i < left.size(); ++i) {
    std::vector<cv::Point2f> corners[2];
    bool ok = true;
    for (int k = 0; k < 2 && ok; ++k) {
      const cv::Mat img = cv::imread((k == 0 ? left[i] : right[i]).string(), cv::IMREAD_GRAYSCALE);
      if (img.empty()) {
        ok = false;
        break;
      }
      size = img.size();
      bool found = false;
      for (int scale = 1; scale <= 2 && !found; ++scale) {
        cv::Mat timg = img;
        if (scale > 1) cv::resize(img, timg, cv::Size(), scale, scale, cv::INTER_LINEAR_EXACT);
        found = cv::findChessboardCorners(
            timg, board, corners[k], cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
        if (found && scale > 1) {
          for (auto& p : corners[k]) p *= 1.0f / static_cast<float>(scale);
        }
      }
      if (!found) {
        ok = false;
        break;
      }
      cv::cornerSubPix(img, corners[k], cv::Size(11, 11), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01));
    }
    if (!ok) continue;
    pts[0].push_back(corners[0]);
    pts[1].push_back(corners[1]);
  }
  std::vector<cv::Point3f> board_pts;
  for (int r = 0; r < inner_rows; ++r)
    for (int c = 0; c < inner_cols; ++c)
      board_pts.emplace_back(static_cast<float>(c * square), static_cast<float>(r * square), 0.0f);
  const std::vector<std::vector<cv::Point3f>> object(pts[0].size(), board_pts);
  cv::Mat K[2], D[2];
  K[0] = cv::initCameraMatrix2D(object, pts[0], size, 0);
  K[1] = cv::initCameraMatrix2D(object, pts[1], size, 0);
  cv::Mat R, T, E, F;
  ReferenceCalibration out;
  out.rms_px = cv::stereoCalibrate(
      object, pts[0], pts[1], K[0], D[0], K[1], D[1], size, R, T, E, F,
      cv::CALIB_FIX_ASPECT_RATIO + cv::CALIB_ZERO_TANGENT_DIST + cv::CALIB_USE_INTRINSIC_GUESS +
          cv::CALIB_SAME_FOCAL_LENGTH + cv::CALIB_RATIONAL_MODEL + cv::CALIB_FIX_K3 +
          cv::CALIB_FIX_K4 + cv::CALIB_FIX_K5,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5));
  double err = 0;
  int npoints = 0;
  std::vector<cv::Vec3f> lines[2];
  for (size_t i = 0; i < pts[0].size(); ++i) {
    const int npt = static_cast<int>(pts[0][i].size());
    cv::Mat imgpt[2];
    for (int k = 0; k < 2; ++k) {
      imgpt[k] = cv::Mat(pts[k][i]);
      cv::undistortPoints(imgpt[k], imgpt[k], K[k], D[k], cv::Mat(), K[k]);
      cv::computeCorrespondEpilines(imgpt[k], k + 1, F, lines[k]);
    }
    for (int j = 0; j < npt; ++j) {
      const cv::Point2f a = imgpt[0].at<cv::Point2f>(j), b = imgpt[1].at<cv::Point2f>(j);
      err +=
          std::abs(a.x * lines[1][static_cast<size_t>(j)][0] +
                   a.y * lines[1][static_cast<size_t>(j)][1] +
                   lines[1][static_cast<size_t>(j)][2]) +
          std::abs(b.x * lines[0][static_cast<size_t>(j)][0] +
                   b.y * lines[0][static_cast<size_t>(j)][1] + lines[0][static_cast<size_t>(j)][2]);
    }
    npoints += npt;
  }
  out.epipolar_px = err / npoints;
  out.pairs_used = static_cast<int>(pts[0].size());
  return out;
}

}  // namespace speechface::test
