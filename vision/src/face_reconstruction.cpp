#include "vision/face_reconstruction.h"

#include <stdexcept>

#include "vision/stereo_geometry.h"

namespace speechface::vision {

const char* to_string(MarkerView v) {
  switch (v) {
    case MarkerView::kBoth:
      return "both";
    case MarkerView::kLeftOnly:
      return "left_only";
    case MarkerView::kRightOnly:
      return "right_only";
    case MarkerView::kNone:
      return "none";
    default:
      return "invalid";
  }
}

FaceReconstructor::FaceReconstructor(const MarkerSet& set, const StereoCalibration& calibration)
    : set_(set), calib_(calibration), marks_(LipLandmarks::from(set)) {}

ReconstructedFrame FaceReconstructor::add(const std::vector<MarkerObservation>& left,
                                          const std::vector<MarkerObservation>& right) {
  const size_t n = set_.size();
  if (left.size() != n || right.size() != n) {
    throw std::invalid_argument("reconstruction: one observation per marker and camera needed");
  }
  ReconstructedFrame f;
  f.markers_in_cam.resize(n);
  f.markers_in_head.resize(n);
  f.residual_px.assign(n, 0.0);
  f.view.assign(n, MarkerView::kNone);
  std::vector<bool> seen(n, false);
  std::vector<Vec2> lp, rp;
  std::vector<size_t> which;
  for (size_t i = 0; i < n; ++i) {
    const bool l = left[i].state == MarkerState::kTracking;
    const bool r = right[i].state == MarkerState::kTracking;
    f.view[i] = l && r ? MarkerView::kBoth
                : l    ? MarkerView::kLeftOnly
                : r    ? MarkerView::kRightOnly
                       : MarkerView::kNone;
    if (!(l && r)) continue;
    lp.push_back(left[i].px);
    rp.push_back(right[i].px);
    which.push_back(i);
  }
  const std::vector<Triangulation> points = triangulate(calib_, lp, rp);
  for (size_t j = 0; j < which.size(); ++j) {
    f.markers_in_cam[which[j]] = points[j].point_in_left_cam;
    f.residual_px[which[j]] = points[j].residual_px;
    seen[which[j]] = true;
  }
  if (!head_) {
    bool all_rigid = true;
    for (int i : set_.with_role(MarkerRole::kRigid))
      all_rigid = all_rigid && seen[static_cast<size_t>(i)];
    if (all_rigid) head_.emplace(set_, f.markers_in_cam);
  }
  if (head_) {
    if (const auto pose = head_->head_from_cam(f.markers_in_cam, seen)) {
      f.head_found = true;
      f.head_from_cam = *pose;
      for (size_t i = 0; i < n; ++i) {
        if (seen[i]) f.markers_in_head[i] = *pose * f.markers_in_cam[i];
      }
      const int needed[] = {marks_.left_corner, marks_.right_corner, marks_.upper_lip,
                            marks_.lower_lip,   marks_.nose,         marks_.chin};
      bool lips_seen = true;
      for (int i : needed) lips_seen = lips_seen && seen[static_cast<size_t>(i)];
      if (lips_seen) f.lips_mm = measure_lips(f.markers_in_head, marks_);
    }
  }
  return f;
}

std::vector<bool> needed_in_both_views(const MarkerSet& set) {
  std::vector<bool> needed(set.size(), false);
  for (int i : set.with_role(MarkerRole::kRigid)) needed[static_cast<size_t>(i)] = true;
  const LipLandmarks l = LipLandmarks::from(set);
  for (int i : {l.left_corner, l.right_corner, l.upper_lip, l.lower_lip, l.nose, l.chin})
    needed[static_cast<size_t>(i)] = true;
  return needed;
}

std::optional<LipParameters> neutral_lips(const std::vector<std::optional<LipParameters>>& lips,
                                          size_t neutral_frames) {
  LipParameters sum{};
  size_t n = 0;
  for (const auto& l : lips) {
    if (n >= neutral_frames) break;
    if (!l) continue;
    for (size_t p = 0; p < 4; ++p) sum[p] += (*l)[p];
    ++n;
  }
  if (n == 0) return std::nullopt;
  for (auto& v : sum) v /= static_cast<double>(n);
  return sum;
}

}  // namespace speechface::vision
