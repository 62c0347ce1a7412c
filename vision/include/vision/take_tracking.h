// A recorded take through the vision pipeline (§3.2): markers placed from the
// init file on the first frame pair, tracked frame by frame in both cameras,
// triangulated, head motion removed, v1..v4 measured, the neutral face (the
// first frames of the take, §4) subtracted. Writes, into `out_dir`:
//   <id>_markers2d.csv  frame,t_s,camera,marker,x_px,y_px,confidence,state
//   <id>_markers3d.csv  frame,t_s,marker,x_mm,y_mm,z_mm,residual_px,view (left camera frame)
//   <id>.csv            t_s,v1,v2,v3,v4 (mm), the corpus trajectory
// t_s is the frame's place on the take's audio.wav timeline (its AV-ring slot).
#pragma once

#include <filesystem>
#include <optional>
#include <stop_token>
#include <string>

#include "capture/take.h"
#include "vision/marker_init.h"
#include "vision/marker_set.h"
#include "vision/marker_tracker.h"
#include "vision/stereo_calibration.h"

namespace speechface::vision {

struct TakeTrackingOptions {
  TrackerOptions tracker;
  size_t neutral_frames = 30;  // §4: each take starts from the neutral face; 0.5 s at 60 fps
  bool keep_markers_in_head = false;  // fill TakeTrackingSummary::markers_in_head
  // Asked: throws capture::Stopped at the next frame pair, <id>.csv unwritten.
  std::stop_token stop;
};

struct TakeTrackingSummary {
  size_t frames = 0;
  size_t frames_with_lips = 0;
  std::vector<std::string> lost;  // "8.3 lost in camera 0 at frame 41"
  // Per frame, each marker in the head frame (mm), where it was reconstructed
  // and the head found; with keep_markers_in_head.
  std::vector<std::vector<std::optional<Vec3>>> markers_in_head;
};

TakeTrackingSummary track_take(capture::TakeReader& take, const MarkerSet& set,
                               const StereoCalibration& calibration, const MarkerInit& init,
                               const TakeTrackingOptions& options,
                               const std::filesystem::path& out_dir, const std::string& id);

}  // namespace speechface::vision
