// From the two cameras' marker observations to 3D markers and lip parameters,
// frame by frame (§3.2): triangulation of each marker seen by both cameras
// (with its reprojection residual), a flag for those seen by one camera only,
// the head pose from the rigid markers, and v1..v4 in the head frame.
// The head frame is fixed by the first frame in which every rigid marker is
// reconstructed. Not thread-safe: one per take or live stream.
#pragma once

#include <optional>
#include <vector>

#include "vision/head_pose.h"
#include "vision/lip_parameters.h"
#include "vision/marker_set.h"
#include "vision/marker_tracker.h"
#include "vision/stereo_calibration.h"

namespace speechface::vision {

enum class MarkerView : int { kInvalid = 0, kBoth = 1, kLeftOnly = 2, kRightOnly = 3, kNone = 4 };
const char* to_string(MarkerView v);

struct ReconstructedFrame {
  std::vector<Vec3> markers_in_cam;   // left camera frame, mm (valid where view == kBoth)
  std::vector<Vec3> markers_in_head;  // head frame, mm (valid where view == kBoth and head found)
  std::vector<double> residual_px;
  std::vector<MarkerView> view;
  bool head_found = false;
  Rigid3 head_from_cam;
  std::optional<LipParameters> lips_mm;  // raw, before the neutral is subtracted
};

class FaceReconstructor {
 public:
  FaceReconstructor(const MarkerSet& set, const StereoCalibration& calibration);
  ReconstructedFrame add(const std::vector<MarkerObservation>& left,
                         const std::vector<MarkerObservation>& right);
  bool has_head_frame() const { return head_.has_value(); }

 private:
  MarkerSet set_;
  StereoCalibration calib_;
  LipLandmarks marks_;
  std::optional<HeadFrame> head_;
};

// The markers the lips are measured from, and the rigid ones the head frame
// is: each needs both views (true), where the others can be missing.
std::vector<bool> needed_in_both_views(const MarkerSet& set);

// The neutral face: the mean lips of the first `neutral_frames` frames that have
// lips (§4: each take starts from a neutral face). Empty when none has.
std::optional<LipParameters> neutral_lips(const std::vector<std::optional<LipParameters>>& lips,
                                          size_t neutral_frames);

}  // namespace speechface::vision
