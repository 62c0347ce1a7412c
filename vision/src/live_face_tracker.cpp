#include "vision/live_face_tracker.h"

#include <stdexcept>

#include "vision/marker_suggestion.h"
#include "vision/stereo_geometry.h"

namespace speechface::vision {

LiveFaceTracker::LiveFaceTracker(const MarkerSet& set, const StereoCalibration& calibration)
    : set_(set),
      recon_(set, calibration),
      calibration_(calibration),
      trackers_{MarkerTracker(set.size()), MarkerTracker(set.size())},
      needed_(needed_in_both_views(set)) {}

void LiveFaceTracker::set_calibration(const StereoCalibration& calibration) {
  calibration_ = calibration;
  recon_ = FaceReconstructor(set_, calibration_);
  neutral_set_ = false;
  neutral_samples_.clear();
}

void LiveFaceTracker::place(int camera, int marker, const Vec2& px, const capture::Image& frame) {
  trackers_[camera].place(static_cast<size_t>(marker), px, frame);
  placement_changed();
}

void LiveFaceTracker::set_not_visible(int camera, int marker) {
  if (marker < 0 || static_cast<size_t>(marker) >= set_.size() || camera < 0 || camera > 1)
    throw std::out_of_range("no such marker or camera");
  const Marker& m = set_[static_cast<size_t>(marker)];
  if (needed_[static_cast<size_t>(marker)]) {
    throw std::invalid_argument(
        m.fdp + " " + m.prompt + " is needed in both views (" +
        (m.role == MarkerRole::kRigid ? "the head's motion is taken out with it"
                                      : "the lip parameters are measured from it") +
        "): turn the camera, or the speaker's head, until this view shows it, then click it");
  }
  trackers_[camera].set_not_visible(static_cast<size_t>(marker));
  placement_changed();
}

void LiveFaceTracker::ask_again_not_visible() {
  for (auto& t : trackers_)
    for (size_t m = 0; m < set_.size(); ++m)
      if (t.observations()[m].state == MarkerState::kNotVisible) t.forget(m);
}

void LiveFaceTracker::placement_changed() {
  if (ready()) {
    recon_ = FaceReconstructor(set_, calibration_);  // a fresh head frame for the new placement
    neutral_set_ = false;
    neutral_samples_.clear();
  }
}

void LiveFaceTracker::clear() {
  trackers_[0] = MarkerTracker(set_.size());
  trackers_[1] = MarkerTracker(set_.size());
  recon_ = FaceReconstructor(set_, calibration_);
  lips_.reset();
  neutral_set_ = false;
  neutral_samples_.clear();
}

void LiveFaceTracker::capture_neutral(int frames) {
  neutral_set_ = false;
  neutral_samples_.clear();
  neutral_frames_wanted_ = frames;
}

bool LiveFaceTracker::next_to_place(int& marker, int& camera) const {
  for (size_t m = 0; m < set_.size(); ++m) {
    for (int c = 0; c < 2; ++c) {
      if (trackers_[c].observations()[m].state == MarkerState::kUnplaced) {
        marker = static_cast<int>(m);
        camera = c;
        return true;
      }
    }
  }
  return false;
}

std::vector<Vec2> LiveFaceTracker::guide(int camera, int marker) const {
  if (camera < 0 || camera > 1 || marker < 0 || static_cast<size_t>(marker) >= set_.size())
    return {};
  const MarkerObservation& o = trackers_[1 - camera].observations()[static_cast<size_t>(marker)];
  if (o.state != MarkerState::kTracking) return {};
  return epipolar_curve(calibration_, 1 - camera, o.px);
}

std::optional<Vec2> LiveFaceTracker::suggestion(int camera, int marker,
                                                const capture::Image& frame) const {
  return suggest_in_second_view(set_, calibration_, trackers_[0].observations(),
                                trackers_[1].observations(), camera, marker, frame);
}

bool LiveFaceTracker::ready() const {
  int m = 0, c = 0;
  return !next_to_place(m, c);
}

void LiveFaceTracker::track(const capture::Image* left, const capture::Image* right) {
  if (left) trackers_[0].track(*left);
  if (right) trackers_[1].track(*right);
  lips_.reset();
  if (!ready() || !left || !right) return;
  const ReconstructedFrame f = recon_.add(trackers_[0].observations(), trackers_[1].observations());
  if (!f.lips_mm) return;
  if (!neutral_set_) {
    neutral_samples_.push_back(*f.lips_mm);
    if (static_cast<int>(neutral_samples_.size()) >= neutral_frames_wanted_) {
      neutral_ = {};
      for (const auto& s : neutral_samples_)
        for (size_t p = 0; p < 4; ++p)
          neutral_[p] += s[p] / static_cast<double>(neutral_samples_.size());
      neutral_set_ = true;
    }
    return;
  }
  LipParameters d;
  for (size_t p = 0; p < 4; ++p) d[p] = (*f.lips_mm)[p] - neutral_[p];
  lips_ = d;
}

}  // namespace speechface::vision
