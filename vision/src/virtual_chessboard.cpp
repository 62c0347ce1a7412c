#include "virtual_chessboard.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace speechface::vision {

std::vector<Vec3> HeldChessboard::inner_corners() const {
  std::vector<Vec3> out;
  out.reserve(static_cast<size_t>(inner_cols * inner_rows));
  for (int r = 0; r < inner_rows; ++r) {
    for (int c = 0; c < inner_cols; ++c) {
      out.push_back(
          {(c - (inner_cols - 1) / 2.0) * square_mm, (r - (inner_rows - 1) / 2.0) * square_mm, 0});
    }
  }
  return out;
}

HeldChessboard waved_chessboard(double t_s, double distance_mm) {
  // Incommensurate slow periods (7–17 s): no two moments a few seconds apart
  // show the board the same way.
  const double w = 2 * std::numbers::pi, deg = std::numbers::pi / 180;
  HeldChessboard b;
  b.rig_from_board.R =
      Mat3::rotation({25 * deg * std::sin(w * t_s / 11.0), 25 * deg * std::sin(w * t_s / 7.3 + 1.0),
                      10 * deg * std::sin(w * t_s / 17.0 + 2.0)});
  b.rig_from_board.t = {30 * std::sin(w * t_s / 9.1 + 0.5), -20 + 20 * std::sin(w * t_s / 13.0),
                        distance_mm + 60 * std::sin(w * t_s / 15.0 + 1.5)};
  return b;
}

namespace detail {
namespace {

// The square wave of period 2 in squares (+1 on (0,1), −1 on (1,2)) averaged
// over [u − w/2, u + w/2]: the difference of its integral, a triangle wave.
double filtered_square(double u, double w) {
  const auto tri = [](double x) {
    const double m = x - 2 * std::floor(x / 2);  // in [0, 2)
    return m < 1 ? m : 2 - m;
  };
  if (w < 1e-6) return (u - 2 * std::floor(u / 2)) < 1 ? 1.0 : -1.0;
  return (tri(u + w / 2) - tri(u - w / 2)) / w;
}

// How much of [u − w/2, u + w/2] lies inside [−half, half].
double filtered_inside(double u, double half, double w) {
  const double lo = std::max(u - w / 2, -half), hi = std::min(u + w / 2, half);
  if (w < 1e-6) return std::abs(u) <= half ? 1.0 : 0.0;
  return std::clamp((hi - lo) / w, 0.0, 1.0);
}

}  // namespace

void draw_chessboard(cv::Mat& img, const cv::Mat& rays, const Rigid3& cam_from_board,
                     const HeldChessboard& b, const cv::Rect& box) {
  const Mat3& R = cam_from_board.R;
  const Vec3 o = cam_from_board.t;
  const Vec3 ex{R.m[0][0], R.m[1][0], R.m[2][0]}, ey{R.m[0][1], R.m[1][1], R.m[2][1]},
      n{R.m[0][2], R.m[1][2], R.m[2][2]};
  const double n_o = n.dot(o);
  const double half_u = (b.inner_cols + 1) / 2.0, half_v = (b.inner_rows + 1) / 2.0;
  const double border = 0.8;  // white border around the squares, in squares
  const float black = 28, white = 228;
  // Board coordinates (in squares) seen along pixel (x, y)'s ray.
  const auto board_at = [&](int x, int y, double& u, double& v) {
    const cv::Vec2f r = rays.at<cv::Vec2f>(y, x);
    const Vec3 d{r[0], r[1], 1.0};
    const double nd = n.dot(d);
    if (std::abs(nd) < 1e-9) return false;
    const double s = n_o / nd;
    if (s <= 0) return false;
    const Vec3 q = d * s - o;
    u = q.dot(ex) / b.square_mm;
    v = q.dot(ey) / b.square_mm;
    return true;
  };
  const cv::Rect inside =
      box & cv::Rect(0, 0, std::min(img.cols, rays.cols) - 1, std::min(img.rows, rays.rows) - 1);
  for (int y = inside.y; y < inside.y + inside.height; ++y) {
    cv::Vec3f* row = img.ptr<cv::Vec3f>(y);
    for (int x = inside.x; x < inside.x + inside.width; ++x) {
      double u, v, ux, vx, uy, vy;
      if (!board_at(x, y, u, v) || !board_at(x + 1, y, ux, vx) || !board_at(x, y + 1, uy, vy))
        continue;
      // The pixel's footprint on the board, in squares.
      const double wu = std::abs(ux - u) + std::abs(uy - u);
      const double wv = std::abs(vx - v) + std::abs(vy - v);
      const double on_board =
          filtered_inside(u, half_u + border, wu) * filtered_inside(v, half_v + border, wv);
      if (on_board <= 0) continue;
      const double in_squares = filtered_inside(u, half_u, wu) * filtered_inside(v, half_v, wv);
      // +1 in the corner square's colour (black), −1 in the other.
      const double checker = filtered_square(u + half_u, wu) * filtered_square(v + half_v, wv);
      const double dark = in_squares * (0.5 + 0.5 * checker);  // 1 black … 0 white
      const float grey = static_cast<float>(white + (black - white) * dark);
      const float a = static_cast<float>(on_board);
      row[x] = row[x] * (1 - a) + cv::Vec3f(grey, grey, grey) * a;
    }
  }
}

}  // namespace detail
}  // namespace speechface::vision
