#include "vision/marker_suggestion.h"

#include <algorithm>
#include <cmath>

#include "vision/head_pose.h"
#include "vision/stereo_geometry.h"

namespace speechface::vision {

std::optional<Vec2> suggest_in_second_view(const MarkerSet& set,
                                           const StereoCalibration& calibration,
                                           const std::vector<MarkerObservation>& left,
                                           const std::vector<MarkerObservation>& right, int camera,
                                           int marker, const capture::Image& frame,
                                           const SnapOptions& snap) {
  const std::vector<MarkerObservation>* views[2] = {&left, &right};
  if (camera < 0 || camera > 1 || marker < 0 || static_cast<size_t>(marker) >= set.size() ||
      left.size() != set.size() || right.size() != set.size())
    return std::nullopt;
  const int other = 1 - camera;
  const MarkerObservation& seen = (*views[other])[static_cast<size_t>(marker)];
  if (seen.state != MarkerState::kTracking) return std::nullopt;
  // The ray through the first view's marker, in the left camera's frame.
  const Rigid3 left_from_right = calibration.right_from_left.inverse();
  Vec3 origin, dir = viewing_ray(other == 0 ? calibration.left : calibration.right, seen.px);
  if (other == 1) {
    origin = left_from_right.t;
    dir = left_from_right.R * dir;
  }
  dir = dir * (1.0 / dir.norm());
  // The face placed so far: the markers tracked in both views, in 3D.
  std::vector<Vec2> lp, rp;
  std::vector<size_t> which;
  for (size_t i = 0; i < set.size(); ++i) {
    if (static_cast<int>(i) == marker || left[i].state != MarkerState::kTracking ||
        right[i].state != MarkerState::kTracking)
      continue;
    lp.push_back(left[i].px);
    rp.push_back(right[i].px);
    which.push_back(i);
  }
  if (which.empty()) return std::nullopt;
  const std::vector<Triangulation> placed = triangulate(calibration, lp, rp);
  std::vector<Vec3> rigid_in_head, rigid_in_cam;
  for (size_t j = 0; j < which.size(); ++j) {
    if (set[which[j]].role != MarkerRole::kRigid) continue;
    rigid_in_head.push_back(set[which[j]].neutral_in_head_mm);
    rigid_in_cam.push_back(placed[j].point_in_left_cam);
  }
  // How far along the ray the marker is expected, and how sure that is.
  double along = 0, window_mm = 0;
  if (rigid_in_head.size() >= 3) {
    const Vec3 expected = fit_rigid(rigid_in_head, rigid_in_cam) *
                          set[static_cast<size_t>(marker)].neutral_in_head_mm;
    along = (expected - origin).dot(dir);
    window_mm = 15;  // a real face's proportions, and the head pose's error
  } else {
    std::vector<double> z;
    for (const auto& t : placed) z.push_back(t.point_in_left_cam.z);
    std::nth_element(z.begin(), z.begin() + static_cast<long>(z.size() / 2), z.end());
    if (dir.z <= 0) return std::nullopt;
    along = (z[z.size() / 2] - origin.z) / dir.z;
    window_mm = 60;  // the face's depth, forehead to jaw
  }
  const auto pixel_at = [&](double d) {
    const Vec3 p = origin + dir * d;
    return camera == 0 ? project(calibration.left, p)
                       : project(calibration.right, calibration.right_from_left * p);
  };
  if (along - window_mm <= 0) return std::nullopt;
  // Along the window in steps the snap's search covers, the marker found
  // nearest the expected pixel that lies on the first view's ray (its
  // triangulation's residual within a pixel).
  const Vec2 expected_px = pixel_at(along);
  const Vec2 a = pixel_at(along - window_mm), b = pixel_at(along + window_mm);
  const double span_px = std::hypot(b.x - a.x, b.y - a.y);
  const int steps = 1 + static_cast<int>(std::ceil(span_px / snap.search_radius_px));
  std::optional<Vec2> best;
  double best_px = 0;
  for (int i = 0; i <= steps; ++i) {
    const Vec2 px = pixel_at(along - window_mm + 2 * window_mm * i / steps);
    if (px.x < 0 || px.y < 0 || px.x >= frame.width || px.y >= frame.height) continue;
    const std::optional<Vec2> found = snap_to_marker(frame, px, snap);
    if (!found) continue;
    const Triangulation t = camera == 0 ? triangulate(calibration, *found, seen.px)
                                        : triangulate(calibration, seen.px, *found);
    if (t.residual_px > 1.0) continue;
    const double off = std::hypot(found->x - expected_px.x, found->y - expected_px.y);
    if (!best || off < best_px) best = found, best_px = off;
  }
  return best;
}

}  // namespace speechface::vision
