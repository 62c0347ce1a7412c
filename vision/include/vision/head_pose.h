// Head motion (§3.2, §4): the paper held the head still with a head-rest; we
// remove it instead. The rigid markers (forehead, nose bridge, inner eye
// corners) define a head frame, and every frame's markers are expressed in it,
// so the lip parameters measure the lips and not the head.
//
// Head frame, from the rigid markers of the neutral face: origin at the nose
// bridge (9.12); x from the right forehead (11.3) to the left (11.2), the
// speaker's left; y up, towards the forehead centre (11.1), made orthogonal to
// x; z = x × y, out of the face.
#pragma once

#include <optional>
#include <vector>

#include "vision/geometry.h"
#include "vision/marker_set.h"

namespace speechface::vision {

// The rigid transform (Kabsch, least squares) that best maps `from` onto `to`:
// to[i] ≈ R from[i] + t. Needs 3 or more non-collinear points.
Rigid3 fit_rigid(const std::vector<Vec3>& from, const std::vector<Vec3>& to);

class HeadFrame {
 public:
  // From the neutral face's markers in the camera frame (all rigid ones seen).
  HeadFrame(const MarkerSet& set, const std::vector<Vec3>& neutral_in_cam);

  // head_from_cam for a frame, from the rigid markers seen in it (`seen[i]`
  // false for a marker not reconstructed). Empty when fewer than 3 are seen.
  std::optional<Rigid3> head_from_cam(const std::vector<Vec3>& markers_in_cam,
                                      const std::vector<bool>& seen) const;
  const Rigid3& neutral_head_from_cam() const { return head_from_neutral_cam_; }

 private:
  std::vector<int> rigid_;
  std::vector<Vec3> rigid_in_head_;
  Rigid3 head_from_neutral_cam_;
};

}  // namespace speechface::vision
