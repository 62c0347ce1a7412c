// Tracking live frame pairs for the operator panel: the operator places each
// marker by clicking it in each view (place()), or says a view cannot see it
// (set_not_visible(): a cheek or jaw marker past the face's edge from one
// camera); the markers the lips and the head frame are measured from are
// needed in both views (needed_in_both_views) and cannot be left out. Every new frame pair is
// tracked and reconstructed; the lips are measured against a neutral face
// captured on request (the mean of the next frames) or, until then, the first
// frames after all markers are placed. Not thread-safe: the vision worker's.
#pragma once

#include <optional>
#include <vector>

#include "capture/frame.h"
#include "vision/face_reconstruction.h"
#include "vision/marker_tracker.h"

namespace speechface::vision {

class LiveFaceTracker {
 public:
  LiveFaceTracker(const MarkerSet& set, const StereoCalibration& calibration);

  const MarkerSet& markers() const { return set_; }
  void set_calibration(const StereoCalibration& calibration);
  // Places (or re-places) `marker` in `camera` at `px` on `frame`.
  void place(int camera, int marker, const Vec2& px, const capture::Image& frame);
  // Marks `marker` as one `camera` cannot see; it is no longer asked for there.
  // Throws, saying what to do, for a marker needed in both views.
  void set_not_visible(int camera, int marker);
  // The markers marked not visible are asked for again.
  void ask_again_not_visible();
  void clear();
  // Tracks a frame pair; a camera without a frame this time passes nullptr.
  void track(const capture::Image* left, const capture::Image* right);
  // The next `frames` frames with lips become the neutral face.
  void capture_neutral(int frames = 30);

  const std::vector<MarkerObservation>& observations(int camera) const {
    return trackers_[camera].observations();
  }
  // The marker (and camera) the operator should place next: markers in order,
  // each in the left view then the right. False when all are placed (or not
  // visible).
  bool next_to_place(int& marker, int& camera) const;
  // Where `marker` can be in `camera`: the epipolar curve of its position in
  // the other camera (stereo_geometry.h); empty unless tracked there.
  std::vector<Vec2> guide(int camera, int marker) const;
  // Where `marker` is in `camera`'s `frame`, from where the other camera has
  // it (marker_suggestion.h); empty when not found.
  std::optional<Vec2> suggestion(int camera, int marker, const capture::Image& frame) const;
  bool ready() const;
  // v1..v4 minus the neutral face, of the last tracked pair.
  std::optional<LipParameters> lips() const { return lips_; }
  bool neutral_captured() const { return neutral_set_; }

 private:
  void placement_changed();

  MarkerSet set_;
  FaceReconstructor recon_;
  StereoCalibration calibration_;
  MarkerTracker trackers_[2];
  std::vector<bool> needed_;  // in both views (needed_in_both_views)
  std::optional<LipParameters> lips_;
  LipParameters neutral_{};
  bool neutral_set_ = false;
  int neutral_frames_wanted_ = 30;
  std::vector<LipParameters> neutral_samples_;
};

}  // namespace speechface::vision
