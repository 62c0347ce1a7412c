#include "vision/virtual_rig.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "virtual_chessboard.h"
#include "vision/face_kinematics.h"
#include "vision/stereo_geometry.h"

namespace speechface::vision {

void VirtualRigOptions::check() const {
  if (width < 64 || height < 64 || focal_px <= 0 || distance_mm <= 100 || baseline_mm <= 0) {
    throw std::invalid_argument("virtual rig: implausible image size or geometry");
  }
  if (lighting_change < 0 || lighting_change >= 1 || noise_sd < 0 || blur_sigma_px < 0) {
    throw std::invalid_argument(
        "virtual rig: lighting change must be in [0, 1), noise and blur not negative");
  }
}

namespace {

// A bank of Gaussian noise, made once for the process (0.2 s): the rig's
// constructor makes it, so a camera's first frame is not late for it.
const cv::Mat& noise_bank() {
  static const cv::Mat bank = [] {
    cv::Mat b(1440, 1920, CV_32FC3);
    cv::RNG rng(0x9E3779B97F4A7C15ULL);
    rng.fill(b, cv::RNG::NORMAL, 0.0, 1.0);
    return b;
  }();
  return bank;
}

}  // namespace

struct VirtualRig::PixelRays {
  std::once_flag once;
  cv::Mat rays;  // CV_32FC2, height × width: undistorted x/z, y/z of each pixel
};

const VirtualRig::PixelRays& VirtualRig::rays(int camera) const {
  PixelRays& r = *rays_[camera];
  std::call_once(r.once, [&] {
    const CameraIntrinsics& k = camera == 0 ? calibration_.left : calibration_.right;
    const int W = options_.width, H = options_.height;
    cv::Mat px(H * W, 1, CV_32FC2);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) px.at<cv::Vec2f>(y * W + x) = cv::Vec2f(x, y);
    const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    const std::vector<double> D(k.distortion.begin(), k.distortion.end());
    cv::Mat out;
    cv::undistortPoints(
        px, out, K, D, cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-9));
    r.rays = out.reshape(2, H);
  });
  return r;
}

VirtualRig::VirtualRig(const MarkerSet& markers, const VirtualRigOptions& options)
    : markers_(markers),
      options_(options),
      rays_{std::make_shared<PixelRays>(), std::make_shared<PixelRays>()} {
  options_.check();
  noise_bank();
  // Rig frame: x right, y down, z forward (OpenCV camera convention), origin
  // between the cameras. Each camera is toed in to look at the face.
  const double half = options_.baseline_mm / 2;
  const double toe = std::atan2(half, options_.distance_mm);
  for (int c = 0; c < 2; ++c) {
    const double side = c == 0 ? -1.0 : 1.0;  // left camera at −x
    Rigid3 rig_from_cam;
    rig_from_cam.R = Mat3::rotation({0, -side * toe, 0});  // yaw towards the centre
    rig_from_cam.t = {side * half, 0, 0};
    cam_from_rig_[c] = rig_from_cam.inverse();
  }
  // The head faces the cameras: head x (speaker's left) = image right, head y
  // up = rig −y, head z (out of the face) = rig −z. Nose bridge a little above
  // the optical centre, so the whole face is in view.
  rig_from_head_.R.m[1][1] = -1;
  rig_from_head_.R.m[2][2] = -1;
  rig_from_head_.t = {0, -30, options_.distance_mm};

  for (int c = 0; c < 2; ++c) {
    CameraIntrinsics& k = c == 0 ? calibration_.left : calibration_.right;
    k.width = options_.width;
    k.height = options_.height;
    k.fx = k.fy = options_.focal_px;
    k.cx = (options_.width - 1) / 2.0;
    k.cy = (options_.height - 1) / 2.0;
    k.distortion = {options_.k1, options_.k2, 0, 0, 0, 0, 0, 0};
  }
  calibration_.right_from_left = cam_from_rig_[1] * cam_from_rig_[0].inverse();
  calibration_.pairs_used = 0;
}

Rigid3 VirtualRig::cam_from_head(int camera, const RigState& state) const {
  return cam_from_rig_[camera] * rig_from_head_ * state.head_motion;
}

std::vector<Vec3> VirtualRig::markers_in_left_cam(const RigState& state) const {
  const Rigid3 T = cam_from_head(0, state);
  std::vector<Vec3> out;
  for (const Vec3& p : markers_for_lips(markers_, state.lips_mm)) out.push_back(T * p);
  return out;
}

std::vector<Vec2> VirtualRig::marker_pixels(int camera, const RigState& state) const {
  const Rigid3 T = cam_from_head(camera, state);
  std::vector<Vec3> in_cam;
  for (const Vec3& p : markers_for_lips(markers_, state.lips_mm)) in_cam.push_back(T * p);
  return project(camera == 0 ? calibration_.left : calibration_.right, in_cam);
}

Vec2 VirtualRig::pixel_of(int camera, const RigState& state, const Vec3& in_head) const {
  return project(camera == 0 ? calibration_.left : calibration_.right,
                 cam_from_head(camera, state) * in_head);
}

std::vector<Vec2> VirtualRig::chessboard_corners(int camera, const HeldChessboard& board) const {
  const Rigid3 T = cam_from_rig_[camera] * board.rig_from_board;
  std::vector<Vec3> in_cam;
  for (const Vec3& p : board.inner_corners()) in_cam.push_back(T * p);
  return project(camera == 0 ? calibration_.left : calibration_.right, in_cam);
}

std::vector<bool> VirtualRig::occluded(int camera, const RigState& state) const {
  const Rigid3 T = cam_from_head(camera, state);
  const std::vector<Vec3> pts = markers_for_lips(markers_, state.lips_mm);
  std::vector<bool> out(pts.size(), false);
  for (size_t i = 0; i < pts.size(); ++i) {
    const Vec3 m = T * pts[i];
    for (const Occluder& o : state.occluders) {
      // The sight line from the camera (origin) to the marker passes through
      // the sphere before reaching the marker.
      const Vec3 c = T * o.centre_in_head_mm;
      const Vec3 dir = m * (1.0 / m.norm());
      const double along = c.dot(dir);
      const Vec3 closest = dir * along;
      if (along > 0 && along < m.norm() &&
          (c - closest).norm() < o.radius_mm + options_.marker_radius_mm) {
        out[i] = true;
      }
    }
  }
  return out;
}

namespace {

cv::Point2d px(const Vec2& v) {
  return {v.x, v.y};
}

// Anti-aliased disc of radius r (px) at sub-pixel centre c, blended with colour.
void draw_disc(cv::Mat& img, const Vec2& c, double r, const cv::Vec3f& colour) {
  const int x0 = std::max(0, static_cast<int>(std::floor(c.x - r - 1)));
  const int x1 = std::min(img.cols - 1, static_cast<int>(std::ceil(c.x + r + 1)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y - r - 1)));
  const int y1 = std::min(img.rows - 1, static_cast<int>(std::ceil(c.y + r + 1)));
  for (int y = y0; y <= y1; ++y) {
    cv::Vec3f* row = img.ptr<cv::Vec3f>(y);
    for (int x = x0; x <= x1; ++x) {
      // Coverage of the pixel by 4×4 sub-samples.
      int inside = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) {
          const double dx = x - 0.375 + 0.25 * sx - c.x, dy = y - 0.375 + 0.25 * sy - c.y;
          inside += dx * dx + dy * dy <= r * r;
        }
      const float a = static_cast<float>(inside) / 16.0f;
      row[x] = row[x] * (1.0f - a) + colour * a;
    }
  }
}

}  // namespace

void VirtualRig::render(int camera, const RigState& state, uint64_t frame_index,
                        capture::Image& out) const {
  if (camera != 0 && camera != 1) throw std::invalid_argument("virtual rig: camera must be 0 or 1");
  const Rigid3 T = cam_from_head(camera, state);
  const CameraIntrinsics& k = camera == 0 ? calibration_.left : calibration_.right;
  const int W = options_.width, H = options_.height;

  // Every point to draw, in the head frame, projected in one call.
  const std::vector<Vec3> m = markers_for_lips(markers_, state.lips_mm);
  const auto at = [&](const char* fdp) { return m[static_cast<size_t>(markers_.index_of(fdp))]; };
  std::vector<Vec3> pts;
  const Vec3 head_centre{0, -28, -70};
  const size_t outline0 = pts.size();
  for (int i = 0; i < 72; ++i) {
    const double a = 2 * std::numbers::pi * i / 72;
    pts.push_back(
        {head_centre.x + 78 * std::cos(a), head_centre.y + 108 * std::sin(a), head_centre.z});
  }
  const size_t centre_i = pts.size();
  pts.push_back(head_centre);
  const size_t eyes0 = pts.size();
  for (double side : {1.0, -1.0}) {
    pts.push_back({side * 32, 2, -12});  // eye
    pts.push_back({side * 32, 16, -8});  // brow
  }
  const size_t lips0 = pts.size();
  for (const Vec3& p : {at("8.3"), at("8.5") + Vec3{0, 3, 0}, at("8.1") + Vec3{0, 3, 0},
                        at("8.6") + Vec3{0, 3, 0}, at("8.4"), at("8.8") - Vec3{0, 3, 0},
                        at("8.2") - Vec3{0, 3, 0}, at("8.7") - Vec3{0, 3, 0}}) {
    pts.push_back(p);
  }
  const double separation = at("8.1").y - at("8.2").y;  // mm, 12 when neutral
  const size_t hole0 = pts.size();
  if (separation > 12.5) {
    const double open = separation - 12.0;
    const Vec3 mid = (at("8.1") + at("8.2")) * 0.5;
    // The opening stops 6 mm short of each corner: the commissures stay closed.
    const double half_width = std::max(2.0, 0.5 * (at("8.3").x - at("8.4").x) - 6.0);
    for (int i = 0; i < 24; ++i) {
      const double a = 2 * std::numbers::pi * i / 24;
      pts.push_back(mid + Vec3{half_width * std::cos(a), open * 0.5 * std::sin(a), 0});
    }
  }
  const size_t hole1 = pts.size();
  const size_t markers0 = pts.size();
  for (const Vec3& p : m) pts.push_back(p);
  const size_t occl0 = pts.size();
  for (const Occluder& o : state.occluders) pts.push_back(o.centre_in_head_mm);
  std::vector<Vec3> in_cam;
  in_cam.reserve(pts.size());
  for (const Vec3& p : pts) in_cam.push_back(T * p);
  const std::vector<Vec2> ip = project(k, in_cam);
  const auto P = [&](size_t i) { return px(ip[i]); };

  // Reused per thread: a frame is a few MB of floats.
  thread_local cv::Mat img, mask, bgr8;
  img.create(H, W, CV_32FC3);
  img.setTo(cv::Scalar(52, 58, 64));  // background, BGR
  // Head outline, filled with skin shaded darker towards its rim.
  std::vector<cv::Point> outline;
  for (size_t i = outline0; i < outline0 + 72; ++i) outline.push_back(P(i));
  const cv::Vec3f skin(120, 150, 205);
  mask.create(H, W, CV_8UC1);
  mask.setTo(0);
  cv::fillConvexPoly(mask, outline, cv::Scalar(255), cv::LINE_AA);
  const Vec2 c = ip[centre_i];
  const cv::RotatedRect ell = cv::fitEllipse(outline);
  const cv::Rect frame(0, 0, W, H);
  const cv::Rect box = cv::boundingRect(outline) & frame;
  // Shade 1 − 0.35·min(1, dx² + dy²), dx and dy relative to the ellipse's half axes.
  thread_local std::vector<float> dx2;
  dx2.resize(static_cast<size_t>(std::max(0, box.width)));
  for (int x = 0; x < box.width; ++x) {
    const double dx = (box.x + x - c.x) / (ell.size.width / 2);
    dx2[static_cast<size_t>(x)] = static_cast<float>(dx * dx);
  }
  for (int y = box.y; y < box.y + box.height; ++y) {
    const uint8_t* mk = mask.ptr<uint8_t>(y) + box.x;
    cv::Vec3f* row = img.ptr<cv::Vec3f>(y) + box.x;
    const double dy = (y - c.y) / (ell.size.height / 2);
    const float dy2 = static_cast<float>(dy * dy);
    for (int x = 0; x < box.width; ++x) {
      if (!mk[x]) continue;
      const float shade = 1.0f - 0.35f * std::min(1.0f, dx2[static_cast<size_t>(x)] + dy2);
      const float a = mk[x] * (1.0f / 255.0f);
      row[x] = row[x] * (1 - a) + skin * (shade * a);
    }
  }
  // What is drawn on the flat background from here on lies inside `drawn`:
  // the optics need to blur only there (a flat colour blurs to itself).
  cv::Rect drawn = box;
  const auto include = [&](const Vec2& p, double r) {
    const int x0 = static_cast<int>(std::floor(p.x - r)),
              y0 = static_cast<int>(std::floor(p.y - r));
    const int x1 = static_cast<int>(std::ceil(p.x + r)), y1 = static_cast<int>(std::ceil(p.y + r));
    drawn |= cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1) & frame;
  };
  // Eyes and brows (not tracked; they make the face a face).
  for (size_t e = eyes0; e < eyes0 + 4; e += 2) {
    include(ip[e], 15);
    include(ip[e + 1], 21);
    cv::ellipse(img, P(e), cv::Size(14, 6), 0, 0, 360, cv::Scalar(235, 235, 240), cv::FILLED,
                cv::LINE_AA);
    cv::circle(img, P(e), 5, cv::Scalar(60, 50, 40), cv::FILLED, cv::LINE_AA);
    cv::ellipse(img, P(e + 1), cv::Size(20, 3), 0, 0, 360, cv::Scalar(50, 60, 80), cv::FILLED,
                cv::LINE_AA);
  }
  // Lips and the mouth opening between them.
  std::vector<cv::Point> lips;
  for (size_t i = lips0; i < lips0 + 8; ++i) {
    lips.push_back(P(i));
    include(ip[i], 2);
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{lips}, cv::Scalar(100, 95, 170),
               cv::LINE_AA);
  if (hole1 > hole0) {
    std::vector<cv::Point> hole;
    for (size_t i = hole0; i < hole1; ++i) {
      hole.push_back(P(i));
      include(ip[i], 2);
    }
    cv::fillConvexPoly(img, hole, cv::Scalar(35, 30, 45), cv::LINE_AA);
  }
  // Markers: dark blue-green discs of radius f·r/Z at their projected centres.
  const std::vector<bool> hidden = occluded(camera, state);
  for (size_t i = 0; i < m.size(); ++i) {
    const double z = in_cam[markers0 + i].z;
    if (z <= 0 || hidden[i]) continue;
    const double r = options_.focal_px * options_.marker_radius_mm / z;
    draw_disc(img, ip[markers0 + i], r, cv::Vec3f(120, 70, 20));
    include(ip[markers0 + i], r + 2);
  }
  // Occluders: a finger-coloured disc over whatever lies behind it.
  for (size_t i = 0; i < state.occluders.size(); ++i) {
    const double z = in_cam[occl0 + i].z;
    if (z > 0) {
      const double r = options_.focal_px * state.occluders[i].radius_mm / z;
      draw_disc(img, ip[occl0 + i], r, cv::Vec3f(110, 140, 200));
      include(ip[occl0 + i], r + 2);
    }
  }
  // A chessboard held up in front of it all.
  if (state.chessboard) {
    const HeldChessboard& b = *state.chessboard;
    const Rigid3 Tb = cam_from_rig_[camera] * b.rig_from_board;
    // Its outline (border included), sampled along the edges: distortion bends them.
    const double hu = ((b.inner_cols + 1) / 2.0 + 1.0) * b.square_mm,
                 hv = ((b.inner_rows + 1) / 2.0 + 1.0) * b.square_mm;
    std::vector<Vec3> edge;
    for (int i = 0; i <= 16; ++i) {
      const double f = -1 + i / 8.0;
      for (const Vec3& p :
           {Vec3{f * hu, -hv, 0}, Vec3{f * hu, hv, 0}, Vec3{-hu, f * hv, 0}, Vec3{hu, f * hv, 0}})
        edge.push_back(Tb * p);
    }
    bool in_front = true;
    for (const Vec3& p : edge) in_front = in_front && p.z > 0;
    if (in_front) {
      std::vector<cv::Point2f> outline_px;
      for (const Vec2& q : project(k, edge))
        outline_px.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y));
      const cv::Rect board_box = cv::boundingRect(outline_px) & frame;
      detail::draw_chessboard(img, rays(camera).rays, Tb, b, board_box);
      drawn |= board_box;
    }
  }
  // Lighting change, optics and sensor.
  // gain · (blur(img) + noise / gain): the gain is applied as the frame becomes
  // 8-bit, in the same pass.
  const double gain =
      1.0 + options_.lighting_change * std::sin(2 * std::numbers::pi * 0.3 * state.t_s);
  if (options_.blur_sigma_px > 0 && !drawn.empty()) {
    // OpenCV's kernel for float images reaches 4σ; the region it reads beyond
    // `drawn` is background, and outside `drawn` the blur would change nothing.
    const int reach = static_cast<int>(std::ceil(4 * options_.blur_sigma_px)) + 1;
    const cv::Rect roi = cv::Rect(drawn.x - reach, drawn.y - reach, drawn.width + 2 * reach,
                                  drawn.height + 2 * reach) &
                         frame;
    cv::Mat part = img(roi);
    cv::GaussianBlur(part, part, cv::Size(0, 0), options_.blur_sigma_px);
  }
  // Sensor noise: the bank, read at a per-frame offset (the same frame index
  // always gets the same noise).
  const cv::Mat& bank = noise_bank();
  const uint64_t h = (frame_index * 2 + static_cast<uint64_t>(camera)) * 0x9E3779B97F4A7C15ULL;
  if (bank.cols > W && bank.rows > H) {
    const int ox = static_cast<int>((h >> 17) % static_cast<uint64_t>(bank.cols - W));
    const int oy = static_cast<int>((h >> 41) % static_cast<uint64_t>(bank.rows - H));
    cv::scaleAdd(bank(cv::Rect(ox, oy, W, H)), options_.noise_sd / gain, img, img);
  } else {  // frames larger than the bank: fresh noise
    thread_local cv::Mat noise;
    noise.create(H, W, CV_32FC3);
    cv::RNG rng(h);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, options_.noise_sd / gain);
    img += noise;
  }
  img.convertTo(bgr8, CV_8UC3, gain);
  const auto format = options_.colour ? capture::PixelFormat::kRgb8 : capture::PixelFormat::kMono8;
  if (out.width != W || out.height != H || out.format != format) out = capture::Image(W, H, format);
  cv::Mat dst(H, W, options_.colour ? CV_8UC3 : CV_8UC1, out.pixels.data());
  cv::cvtColor(bgr8, dst, options_.colour ? cv::COLOR_BGR2RGB : cv::COLOR_BGR2GRAY);
}

capture::Image VirtualRig::render(int camera, const RigState& state, uint64_t frame_index) const {
  capture::Image out;
  render(camera, state, frame_index, out);
  return out;
}

}  // namespace speechface::vision
