#include "vision/stereo_calibration.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

#include "cv_convert.h"
#include "image_convert.h"

namespace speechface::vision {
namespace {

using Points2 = std::vector<std::vector<cv::Point2f>>;
using Points3 = std::vector<std::vector<cv::Point3f>>;

int distortion_flags(const DistortionModel& m) {
  int flags = 0;
  if (!m.tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (m.radial < 3) flags |= cv::CALIB_FIX_K3;
  if (m.radial < 2) flags |= cv::CALIB_FIX_K2;
  if (m.radial < 1) flags |= cv::CALIB_FIX_K1;
  return flags;
}

// Mean over points of the two point-to-epiline distances (the measure of
// OpenCV's stereo_calib sample), on undistorted points.
double epipolar_error(const Points2& left, const Points2& right, const cv::Mat K[2],
                      const cv::Mat D[2], const cv::Mat& F) {
  double err = 0;
  size_t n = 0;
  for (size_t i = 0; i < left.size(); ++i) {
    std::vector<cv::Point2f> u[2];
    std::vector<cv::Vec3f> lines[2];
    cv::undistortPoints(left[i], u[0], K[0], D[0], cv::noArray(), K[0]);
    cv::undistortPoints(right[i], u[1], K[1], D[1], cv::noArray(), K[1]);
    cv::computeCorrespondEpilines(u[0], 1, F, lines[0]);
    cv::computeCorrespondEpilines(u[1], 2, F, lines[1]);
    for (size_t j = 0; j < u[0].size(); ++j) {
      err += std::abs(u[0][j].x * lines[1][j][0] + u[0][j].y * lines[1][j][1] + lines[1][j][2]) +
             std::abs(u[1][j].x * lines[0][j][0] + u[1][j].y * lines[0][j][1] + lines[0][j][2]);
    }
    n += u[0].size();
  }
  return err / static_cast<double>(n);
}

StereoCalibration refine_stereo(const Points3& object, const Points2& left, const Points2& right,
                                cv::Size size, cv::Mat K[2], cv::Mat D[2],
                                const DistortionModel& model) {
  cv::Mat R, T, E, F;
  const double rms = cv::stereoCalibrate(
      object, left, right, K[0], D[0], K[1], D[1], size, R, T, E, F,
      cv::CALIB_USE_INTRINSIC_GUESS | distortion_flags(model),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-7));
  StereoCalibration c;
  c.left = detail::intrinsics(K[0], D[0], size);
  c.right = detail::intrinsics(K[1], D[1], size);
  c.right_from_left.R = detail::from_cv(cv::Matx33d(R));
  c.right_from_left.t = {T.at<double>(0), T.at<double>(1), T.at<double>(2)};
  c.rms_px = rms;
  c.epipolar_px = epipolar_error(left, right, K, D, F);
  c.pairs_used = static_cast<int>(left.size());
  return c;
}

bool find_board(const cv::Mat& grey, cv::Size board, std::vector<cv::Point2f>& corners) {
  if (!cv::findChessboardCorners(grey, board, corners,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return false;
  }
  cv::cornerSubPix(grey, corners, cv::Size(11, 11), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
  return true;
}

}  // namespace

bool chessboard_visible(const capture::Image& image, const ChessboardOptions& board) {
  cv::Mat storage;
  std::vector<cv::Point2f> corners;
  return cv::findChessboardCorners(detail::grey_of(image, storage),
                                   cv::Size(board.inner_cols, board.inner_rows), corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
}

ChessboardReport calibrate_from_chessboards(const std::vector<std::filesystem::path>& left,
                                            const std::vector<std::filesystem::path>& right,
                                            const ChessboardOptions& o) {
  if (left.size() != right.size()) {
    throw std::invalid_argument("calibration: " + std::to_string(left.size()) +
                                " left images but " + std::to_string(right.size()) +
                                " right images; give them in pairs");
  }
  if (o.inner_cols < 2 || o.inner_rows < 2 || o.square_mm <= 0) {
    throw std::invalid_argument(
        "calibration: the board needs at least 2x2 inner corners and a "
        "positive square size");
  }
  const cv::Size board(o.inner_cols, o.inner_rows);
  ChessboardReport report;
  Points2 pts[2];
  cv::Size size;
  for (size_t i = 0; i < left.size(); ++i) {
    const cv::Mat img[2] = {cv::imread(left[i].string(), cv::IMREAD_GRAYSCALE),
                            cv::imread(right[i].string(), cv::IMREAD_GRAYSCALE)};
    const std::filesystem::path* names[2] = {&left[i], &right[i]};
    std::string why;
    std::vector<cv::Point2f> corners[2];
    for (int k = 0; k < 2 && why.empty(); ++k) {
      if (img[k].empty()) {
        why = names[k]->string() + " cannot be read as an image";
      } else if (size.area() > 0 && img[k].size() != size) {
        why = names[k]->string() + " differs in size from the first image";
      } else if (!find_board(img[k], board, corners[k])) {
        why = "no " + std::to_string(o.inner_cols) + "x" + std::to_string(o.inner_rows) +
              " board found in " + names[k]->filename().string();
      }
    }
    if (!why.empty()) {
      report.rejected.push_back(left[i].string() + ": " + why);
      continue;
    }
    size = img[0].size();
    pts[0].push_back(corners[0]);
    pts[1].push_back(corners[1]);
    report.used.push_back(left[i].string());
  }
  if (pts[0].size() < 3) {
    std::string msg = "calibration needs at least 3 pairs showing the whole board; " +
                      std::to_string(pts[0].size()) + " of " + std::to_string(left.size()) +
                      " qualified";
    for (const auto& r : report.rejected) msg += "\n  " + r;
    throw std::runtime_error(msg);
  }
  std::vector<cv::Point3f> board_pts;
  for (int r = 0; r < o.inner_rows; ++r)
    for (int c = 0; c < o.inner_cols; ++c)
      board_pts.emplace_back(static_cast<float>(c * o.square_mm),
                             static_cast<float>(r * o.square_mm), 0.0f);
  const Points3 object(pts[0].size(), board_pts);
  cv::Mat K[2], D[2];
  for (int k = 0; k < 2; ++k) {
    std::vector<cv::Mat> rv, tv;
    D[k] = cv::Mat::zeros(1, 8, CV_64F);
    cv::calibrateCamera(object, pts[k], size, K[k], D[k], rv, tv, distortion_flags(o.model));
  }
  report.calibration = refine_stereo(object, pts[0], pts[1], size, K, D, o.model);
  return report;
}

StereoCalibration calibrate_from_target(const std::vector<TargetView>& views, int width, int height,
                                        const DistortionModel& model) {
  if (views.empty()) throw std::invalid_argument("calibration: no target views");
  Points3 object;
  Points2 pts[2];
  for (const auto& v : views) {
    if (v.points_mm.size() < 6 || v.left_px.size() != v.points_mm.size() ||
        v.right_px.size() != v.points_mm.size()) {
      throw std::invalid_argument(
          "calibration: each target view needs >= 6 points seen in both "
          "cameras");
    }
    std::vector<cv::Point3f> o;
    std::vector<cv::Point2f> l, r;
    for (size_t i = 0; i < v.points_mm.size(); ++i) {
      o.emplace_back(static_cast<float>(v.points_mm[i].x), static_cast<float>(v.points_mm[i].y),
                     static_cast<float>(v.points_mm[i].z));
      l.emplace_back(static_cast<float>(v.left_px[i].x), static_cast<float>(v.left_px[i].y));
      r.emplace_back(static_cast<float>(v.right_px[i].x), static_cast<float>(v.right_px[i].y));
    }
    object.push_back(o);
    pts[0].push_back(l);
    pts[1].push_back(r);
  }
  const cv::Size size(width, height);
  cv::Mat K[2], D[2];
  for (int k = 0; k < 2; ++k) {
    // DLT: the 3×4 projection of the first view from its 2D-3D pairs, then
    // K from its RQ decomposition: the start a non-planar target needs.
    const auto& o = object[0];
    const auto& p = pts[k][0];
    cv::Mat A(static_cast<int>(2 * o.size()), 12, CV_64F, cv::Scalar(0));
    for (size_t i = 0; i < o.size(); ++i) {
      const double X[4] = {o[i].x, o[i].y, o[i].z, 1.0};
      double* r0 = A.ptr<double>(static_cast<int>(2 * i));
      double* r1 = A.ptr<double>(static_cast<int>(2 * i + 1));
      for (int j = 0; j < 4; ++j) {
        r0[j] = X[j];
        r0[8 + j] = -p[i].x * X[j];
        r1[4 + j] = X[j];
        r1[8 + j] = -p[i].y * X[j];
      }
    }
    cv::Mat w, u, vt;
    cv::SVD::compute(A, w, u, vt, cv::SVD::FULL_UV);
    const cv::Mat P = vt.row(11).reshape(1, 3);
    cv::Mat Kd, Rd, td;
    cv::decomposeProjectionMatrix(P, Kd, Rd, td);
    Kd /= Kd.at<double>(2, 2);
    Kd.at<double>(0, 1) = 0;  // OpenCV's model has no skew
    K[k] = Kd;
    D[k] = cv::Mat::zeros(1, 8, CV_64F);
    std::vector<cv::Mat> rv, tv;
    cv::calibrateCamera(object, pts[k], size, K[k], D[k], rv, tv,
                        cv::CALIB_USE_INTRINSIC_GUESS | distortion_flags(model));
  }
  return refine_stereo(object, pts[0], pts[1], size, K, D, model);
}

void StereoCalibration::save(const std::filesystem::path& path) const {
  cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error(path.string() + ": cannot create");
  fs << "format"
     << "speechface-stereo-calibration-1";
  fs << "image_width" << left.width << "image_height" << left.height;
  fs << "K_left" << cv::Mat(detail::camera_matrix(left)) << "D_left" << detail::distortion(left);
  fs << "K_right" << cv::Mat(detail::camera_matrix(right)) << "D_right"
     << detail::distortion(right);
  fs << "R" << cv::Mat(detail::to_cv(right_from_left.R));
  fs << "T" << cv::Mat(cv::Vec3d(right_from_left.t.x, right_from_left.t.y, right_from_left.t.z));
  fs << "rms_px" << rms_px << "epipolar_px" << epipolar_px << "pairs_used" << pairs_used;
}

namespace {

StereoCalibration load_calibration(const std::filesystem::path& path) {
  cv::FileStorage fs;
  try {
    if (!std::filesystem::exists(path)) throw std::runtime_error("no such file");
    fs.open(path.string(), cv::FileStorage::READ);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": not a readable calibration file (" + e.what() +
                             "); make one with `speechface calibrate`");
  }
  if (!fs.isOpened() ||
      static_cast<std::string>(fs["format"]) != "speechface-stereo-calibration-1") {
    throw std::runtime_error(path.string() +
                             ": not a speechface calibration file; make one with `speechface "
                             "calibrate`");
  }
  auto mat = [&](const char* key, int rows, int cols) {
    cv::Mat m;
    try {
      fs[key] >> m;
    } catch (const cv::Exception&) {
      m.release();
    }
    if (m.rows * m.cols != rows * cols) {
      throw std::runtime_error(path.string() + ": field '" + key + "' is missing or malformed");
    }
    m.convertTo(m, CV_64F);
    return m.reshape(1, rows);
  };
  const int w = static_cast<int>(fs["image_width"]), h = static_cast<int>(fs["image_height"]);
  if (w <= 0 || h <= 0) throw std::runtime_error(path.string() + ": image size is missing");
  StereoCalibration c;
  const cv::Size size(w, h);
  const cv::Mat K_left = mat("K_left", 3, 3), D_left = mat("D_left", 1, 8);
  const cv::Mat K_right = mat("K_right", 3, 3), D_right = mat("D_right", 1, 8);
  c.left = detail::intrinsics(K_left, D_left, size);
  c.right = detail::intrinsics(K_right, D_right, size);
  c.right_from_left.R = detail::from_cv(cv::Matx33d(mat("R", 3, 3)));
  const cv::Mat T = mat("T", 3, 1);
  c.right_from_left.t = {T.at<double>(0), T.at<double>(1), T.at<double>(2)};
  c.rms_px = static_cast<double>(fs["rms_px"]);
  c.epipolar_px = static_cast<double>(fs["epipolar_px"]);
  c.pairs_used = static_cast<int>(fs["pairs_used"]);
  if (c.left.fx <= 0 || c.right.fx <= 0) {
    throw std::runtime_error(path.string() + ": focal lengths are not positive");
  }
  return c;
}

}  // namespace

StereoCalibration StereoCalibration::load(const std::filesystem::path& path) {
  try {
    return load_calibration(path);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": not a readable calibration file (" + e.err +
                             "); make one with `speechface calibrate`");
  }
}

void StereoCalibration::check_image_size(int width, int height) const {
  if (width != left.width || height != left.height) {
    throw std::runtime_error("the calibration is for " + std::to_string(left.width) + "x" +
                             std::to_string(left.height) + " images but the frames are " +
                             std::to_string(width) + "x" + std::to_string(height) +
                             "; calibrate at this resolution");
  }
}

}  // namespace speechface::vision
