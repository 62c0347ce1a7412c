#include "vision/stereo_geometry.h"

#include <opencv2/calib3d.hpp>

#include <stdexcept>
#include <vector>

#include "cv_convert.h"

namespace speechface::vision {

std::vector<Vec2> project(const CameraIntrinsics& camera, const std::vector<Vec3>& points) {
  if (points.empty()) return {};
  std::vector<cv::Point3d> in;
  in.reserve(points.size());
  for (const Vec3& p : points) in.emplace_back(p.x, p.y, p.z);
  std::vector<cv::Point2d> out;
  cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), detail::camera_matrix(camera),
                    detail::distortion(camera), out);
  std::vector<Vec2> px(out.size());
  for (size_t i = 0; i < out.size(); ++i) px[i] = {out[i].x, out[i].y};
  return px;
}

Vec2 project(const CameraIntrinsics& camera, const Vec3& p) {
  return project(camera, std::vector<Vec3>{p}).front();
}

namespace {

std::vector<cv::Point2d> normalised(const CameraIntrinsics& c, const std::vector<Vec2>& px) {
  std::vector<cv::Point2d> in, out;
  for (const Vec2& p : px) in.emplace_back(p.x, p.y);
  cv::undistortPoints(in, out, detail::camera_matrix(c), detail::distortion(c), cv::noArray(),
                      cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-9));
  return out;
}

// Projections of points X (left camera frame) into one camera (pose rvec, t) and
// d(pixel)/dX per point: projectPoints' d/dt, times R (p_cam = R X + t).
void project_with_jacobian(const CameraIntrinsics& c, const cv::Matx33d& R, const cv::Vec3d& t,
                           const std::vector<cv::Point3d>& X, std::vector<cv::Point2d>& px,
                           std::vector<cv::Matx23d>& dpx_dX) {
  cv::Vec3d rvec;
  cv::Rodrigues(R, rvec);
  cv::Mat J;
  cv::projectPoints(X, rvec, t, detail::camera_matrix(c), detail::distortion(c), px, J);
  dpx_dX.resize(X.size());
  for (size_t i = 0; i < X.size(); ++i) {
    cv::Matx23d dpdt;
    for (int r = 0; r < 2; ++r)
      for (int k = 0; k < 3; ++k) dpdt(r, k) = J.at<double>(static_cast<int>(2 * i) + r, 3 + k);
    dpx_dX[i] = dpdt * R;
  }
}

}  // namespace

Vec3 viewing_ray(const CameraIntrinsics& camera, const Vec2& px) {
  const cv::Point2d n = normalised(camera, {px}).front();
  return {n.x, n.y, 1.0};
}

std::vector<Triangulation> triangulate(const StereoCalibration& calib,
                                       const std::vector<Vec2>& left_px,
                                       const std::vector<Vec2>& right_px) {
  if (left_px.size() != right_px.size()) {
    throw std::invalid_argument("triangulate: left and right point counts differ");
  }
  std::vector<Triangulation> out(left_px.size());
  if (left_px.empty()) return out;
  const std::vector<cv::Point2d> nl = normalised(calib.left, left_px);
  const std::vector<cv::Point2d> nr = normalised(calib.right, right_px);
  const cv::Matx33d R = detail::to_cv(calib.right_from_left.R);
  const cv::Vec3d t(calib.right_from_left.t.x, calib.right_from_left.t.y,
                    calib.right_from_left.t.z);
  const cv::Matx34d P1(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0);
  const cv::Matx34d P2(R(0, 0), R(0, 1), R(0, 2), t[0], R(1, 0), R(1, 1), R(1, 2), t[1], R(2, 0),
                       R(2, 1), R(2, 2), t[2]);
  cv::Mat Xh;
  cv::triangulatePoints(P1, P2, nl, nr, Xh);
  std::vector<cv::Point3d> X(left_px.size());
  for (size_t i = 0; i < X.size(); ++i) {
    const int c = static_cast<int>(i);
    const double w = Xh.at<double>(3, c);
    X[i] = {Xh.at<double>(0, c) / w, Xh.at<double>(1, c) / w, Xh.at<double>(2, c) / w};
  }
  // Gauss-Newton on each point's four pixel residuals, all points per call.
  std::vector<cv::Point2d> pl, pr;
  std::vector<cv::Matx23d> jl, jr;
  std::vector<double> cost(X.size(), 1e300);
  const cv::Matx33d I = cv::Matx33d::eye();
  for (int iter = 0; iter < 6; ++iter) {
    project_with_jacobian(calib.left, I, cv::Vec3d(0, 0, 0), X, pl, jl);
    project_with_jacobian(calib.right, R, t, X, pr, jr);
    bool moved = false;
    for (size_t i = 0; i < X.size(); ++i) {
      const cv::Vec2d el(pl[i].x - left_px[i].x, pl[i].y - left_px[i].y);
      const cv::Vec2d er(pr[i].x - right_px[i].x, pr[i].y - right_px[i].y);
      const double c = el.dot(el) + er.dot(er);
      out[i].residual_px = std::sqrt(c / 2.0);
      if (c > cost[i]) continue;  // the last step did not help: keep the point
      cost[i] = c;
      out[i].point_in_left_cam = {X[i].x, X[i].y, X[i].z};
      const cv::Matx33d JtJ = jl[i].t() * jl[i] + jr[i].t() * jr[i];
      const cv::Vec3d Jte = jl[i].t() * el + jr[i].t() * er;
      const cv::Vec3d step = JtJ.solve(-Jte, cv::DECOMP_SVD);
      if (cv::norm(step) > 1e-7) moved = true;
      X[i] += cv::Point3d(step[0], step[1], step[2]);
    }
    if (!moved) break;
  }
  // Residuals of the points kept.
  for (size_t i = 0; i < X.size(); ++i) out[i].residual_px = std::sqrt(cost[i] / 2.0);
  return out;
}

Triangulation triangulate(const StereoCalibration& calib, const Vec2& left_px,
                          const Vec2& right_px) {
  return triangulate(calib, std::vector<Vec2>{left_px}, std::vector<Vec2>{right_px}).front();
}

std::vector<Vec2> epipolar_curve(const StereoCalibration& calib, int from, const Vec2& px,
                                 double near_mm, double far_mm, int points) {
  if (from != 0 && from != 1) throw std::invalid_argument("epipolar curve: camera 0 or 1");
  if (!(near_mm > 0 && far_mm > near_mm) || points < 2)
    throw std::invalid_argument("epipolar curve: 0 < near < far and two points or more");
  const CameraIntrinsics& a = from == 0 ? calib.left : calib.right;
  const CameraIntrinsics& b = from == 0 ? calib.right : calib.left;
  const Rigid3 b_from_a = from == 0 ? calib.right_from_left : calib.right_from_left.inverse();
  const Vec3 ray = viewing_ray(a, px);
  // Even in inverse depth, which is even along the line in the other image.
  std::vector<Vec3> along;
  for (int i = 0; i < points; ++i) {
    const double w = static_cast<double>(i) / (points - 1);
    const double z = 1.0 / (1.0 / near_mm + w * (1.0 / far_mm - 1.0 / near_mm));
    const Vec3 p = b_from_a * (ray * z);
    if (p.z <= 0) continue;
    // Far outside the picture a lens model can fold points back into it.
    const double u = b.fx * p.x / p.z + b.cx, v = b.fy * p.y / p.z + b.cy;
    if (u > -0.25 * b.width && u < 1.25 * b.width && v > -0.25 * b.height && v < 1.25 * b.height)
      along.push_back(p);
  }
  std::vector<Vec2> curve;
  for (const Vec2& q : project(b, along))
    if (q.x >= 0 && q.y >= 0 && q.x < b.width && q.y < b.height) curve.push_back(q);
  return curve;
}

}  // namespace speechface::vision
