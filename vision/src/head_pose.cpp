#include "vision/head_pose.h"

#include <opencv2/core.hpp>

#include <stdexcept>

#include "cv_convert.h"

namespace speechface::vision {

Rigid3 fit_rigid(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  if (from.size() != to.size() || from.size() < 3) {
    throw std::invalid_argument("rigid fit needs 3 or more point pairs");
  }
  const double n = static_cast<double>(from.size());
  Vec3 cf, ct;
  for (size_t i = 0; i < from.size(); ++i) {
    cf = cf + from[i] * (1.0 / n);
    ct = ct + to[i] * (1.0 / n);
  }
  cv::Matx33d H = cv::Matx33d::zeros();
  for (size_t i = 0; i < from.size(); ++i) {
    const Vec3 a = from[i] - cf, b = to[i] - ct;
    const double av[3] = {a.x, a.y, a.z}, bv[3] = {b.x, b.y, b.z};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) H(r, c) += av[r] * bv[c];
  }
  cv::Mat w, u, vt;
  cv::SVD::compute(cv::Mat(H), w, u, vt);
  const cv::Matx33d U(u), Vt(vt);
  const double d = cv::determinant(Vt.t() * U.t()) < 0 ? -1.0 : 1.0;
  const cv::Matx33d S(1, 0, 0, 0, 1, 0, 0, 0, d);
  const cv::Matx33d R = Vt.t() * S * U.t();
  Rigid3 out;
  out.R = detail::from_cv(R);
  out.t = ct - out.R * cf;
  return out;
}

HeadFrame::HeadFrame(const MarkerSet& set, const std::vector<Vec3>& neutral_in_cam) {
  if (neutral_in_cam.size() != set.size()) {
    throw std::invalid_argument("head frame: one neutral position per marker is needed");
  }
  rigid_ = set.with_role(MarkerRole::kRigid);
  const Vec3 origin = neutral_in_cam[static_cast<size_t>(set.index_of("9.12"))];
  const Vec3 left = neutral_in_cam[static_cast<size_t>(set.index_of("11.2"))];
  const Vec3 right = neutral_in_cam[static_cast<size_t>(set.index_of("11.3"))];
  const Vec3 top = neutral_in_cam[static_cast<size_t>(set.index_of("11.1"))];
  Vec3 x = left - right;
  x = x * (1.0 / x.norm());
  Vec3 y = top - origin;
  y = y - x * y.dot(x);
  y = y * (1.0 / y.norm());
  const Vec3 z = x.cross(y);
  // cam_from_head has the axes as columns; head_from_cam is its inverse.
  Rigid3 cam_from_head;
  const Vec3 axes[3] = {x, y, z};
  for (int c = 0; c < 3; ++c) {
    cam_from_head.R.m[0][c] = axes[c].x;
    cam_from_head.R.m[1][c] = axes[c].y;
    cam_from_head.R.m[2][c] = axes[c].z;
  }
  cam_from_head.t = origin;
  head_from_neutral_cam_ = cam_from_head.inverse();
  for (int i : rigid_) {
    rigid_in_head_.push_back(head_from_neutral_cam_ * neutral_in_cam[static_cast<size_t>(i)]);
  }
}

std::optional<Rigid3> HeadFrame::head_from_cam(const std::vector<Vec3>& markers_in_cam,
                                               const std::vector<bool>& seen) const {
  std::vector<Vec3> in_cam, in_head;
  for (size_t j = 0; j < rigid_.size(); ++j) {
    const auto i = static_cast<size_t>(rigid_[j]);
    if (i < seen.size() && seen[i]) {
      in_cam.push_back(markers_in_cam[i]);
      in_head.push_back(rigid_in_head_[j]);
    }
  }
  if (in_cam.size() < 3) return std::nullopt;
  return fit_rigid(in_cam, in_head);
}

}  // namespace speechface::vision
