// The virtual rig: what the real rig (§3) would see, rendered with known truth.
//
// A face carrying the 27 markers (face_kinematics.h moves them with v1..v4) is
// seen by two cameras with known intrinsics, radial distortion and baseline at
// 648×484 (§3), toed in to meet at the face. Frames show the head's outline,
// skin shading, eyes, lips and the mouth opening (ending short of the lip
// corners, where the lips stay joined), the markers as small dark
// discs (anti-aliased at their exact projected centre), optional occluders (a
// finger before the face), lighting that changes over time, optical blur and
// sensor noise (seeded by the frame index, so frames are reproducible), and
// on request a chessboard held up for calibration.
// Immutable after construction; render() is thread-safe.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "capture/frame.h"
#include "vision/geometry.h"
#include "vision/lip_parameters.h"
#include "vision/marker_set.h"
#include "vision/stereo_calibration.h"

namespace speechface::vision {

struct VirtualRigOptions {
  int width = 648;  // §3: 648×484 video
  int height = 484;
  double focal_px = 1000.0;
  double baseline_mm = 120.0;
  double distance_mm = 500.0;    // cameras to the nose bridge
  double k1 = -0.12, k2 = 0.05;  // radial distortion, both cameras
  double marker_radius_mm = 2.5;
  double noise_sd = 2.0;          // sensor noise, grey levels
  double blur_sigma_px = 0.6;     // optics
  double lighting_change = 0.15;  // relative gain swing, 0.3 Hz
  bool colour = true;             // Rgb8 frames, else Mono8
  void check() const;
};

// A finger (sphere) in front of the face, in the head frame.
struct Occluder {
  Vec3 centre_in_head_mm;
  double radius_mm = 10.0;
};

// A chessboard held up before the face, to calibrate the rig as the real one
// is calibrated. Board frame: origin at the board's centre, x along a row of
// inner corners, y down the columns, z away from the cameras; the checkered
// area is (inner_cols + 1) × (inner_rows + 1) squares, with a white border.
struct HeldChessboard {
  int inner_cols = 9, inner_rows = 6;
  double square_mm = 15;
  Rigid3 rig_from_board;  // rig frame: between the cameras, x right, y down, z forward
  // The inner corners in the board frame, row by row (OpenCV's order).
  std::vector<Vec3> inner_corners() const;
};

// The board as an operator shows it to the cameras: held `distance_mm` from
// them, slowly moved about and tilted by up to 25° either way, so that pairs
// captured a few seconds apart see it from different angles.
HeldChessboard waved_chessboard(double t_s, double distance_mm = 420);

struct RigState {
  double t_s = 0;
  LipParameters lips_mm{};  // v1..v4 deltas from the neutral face
  Rigid3 head_motion;       // applied in the head frame (about the nose bridge)
  std::vector<Occluder> occluders;
  std::optional<HeldChessboard> chessboard;  // drawn in front of the face
};

class VirtualRig {
 public:
  VirtualRig(const MarkerSet& markers, const VirtualRigOptions& options = {});

  const VirtualRigOptions& options() const { return options_; }
  const MarkerSet& markers() const { return markers_; }
  // The exact calibration of the two cameras (world = left camera frame).
  const StereoCalibration& calibration() const { return calibration_; }

  // Marker centres in the left camera's frame (mm).
  std::vector<Vec3> markers_in_left_cam(const RigState& state) const;
  // Their true pixel positions in camera 0 (left) or 1 (right).
  std::vector<Vec2> marker_pixels(int camera, const RigState& state) const;
  // The pixel of any point of the head frame (e.g. an occluder's centre).
  Vec2 pixel_of(int camera, const RigState& state, const Vec3& in_head) const;
  // Whether each marker is hidden by an occluder in that camera.
  std::vector<bool> occluded(int camera, const RigState& state) const;
  // The true pixels of a held chessboard's inner corners, in OpenCV's order.
  std::vector<Vec2> chessboard_corners(int camera, const HeldChessboard& board) const;
  // The frame camera `camera` sees; `frame_index` seeds the noise.
  capture::Image render(int camera, const RigState& state, uint64_t frame_index) const;
  // The same, into `out`, whose buffer is reused when it has the size already.
  void render(int camera, const RigState& state, uint64_t frame_index, capture::Image& out) const;

 private:
  struct PixelRays;  // every pixel's undistorted viewing ray, made when first needed
  const PixelRays& rays(int camera) const;
  Rigid3 cam_from_head(int camera, const RigState& state) const;
  MarkerSet markers_;
  VirtualRigOptions options_;
  StereoCalibration calibration_;
  Rigid3 cam_from_rig_[2];
  Rigid3 rig_from_head_;
  std::shared_ptr<PixelRays> rays_[2];
};

}  // namespace speechface::vision
