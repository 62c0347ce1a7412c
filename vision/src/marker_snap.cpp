#include "vision/marker_snap.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "image_convert.h"

namespace speechface::vision {
namespace {

// Offset of a parabola's vertex through (-1, a), (0, b), (1, c).
double vertex(double a, double b, double c) {
  const double d = a - 2 * b + c;
  return std::abs(d) > 1e-12 ? std::clamp(0.5 * (a - c) / d, -0.5, 0.5) : 0.0;
}

}  // namespace

std::optional<Vec2> snap_to_marker(const capture::Image& frame, const Vec2& click,
                                   const SnapOptions& o) {
  const double r = o.marker_radius_px;
  const int margin = static_cast<int>(std::ceil(o.search_radius_px + 3 * 2 * r)) + 1;
  const int cx = static_cast<int>(std::lround(click.x)),
            cy = static_cast<int>(std::lround(click.y));
  const cv::Rect roi = cv::Rect(cx - margin, cy - margin, 2 * margin + 1, 2 * margin + 1) &
                       cv::Rect(0, 0, frame.width, frame.height);
  if (roi.width < 3 || roi.height < 3) return std::nullopt;
  cv::Mat storage, patch, centre, surround;
  detail::grey_of(frame, roi, storage).convertTo(patch, CV_32F);
  cv::GaussianBlur(patch, centre, cv::Size(), 0.5 * r, 0.5 * r, cv::BORDER_REPLICATE);
  cv::GaussianBlur(patch, surround, cv::Size(), 2.0 * r, 2.0 * r, cv::BORDER_REPLICATE);
  const cv::Mat dog = centre - surround;
  // The blobs of either polarity within the search radius: local extrema of the
  // difference of Gaussians. The nearest to the click of those at least half as
  // strong as the strongest (a neighbouring marker may be as close as the one
  // meant, but it is further from where the operator clicked).
  const double px = click.x - roi.x, py = click.y - roi.y;
  const double r2 = o.search_radius_px * o.search_radius_px;
  const auto inside = [&](int x, int y) { return (x - px) * (x - px) + (y - py) * (y - py) <= r2; };
  const auto strength = [&](int x, int y) { return std::abs(dog.at<float>(y, x)); };
  float best = 0;
  for (int y = 1; y + 1 < dog.rows; ++y)
    for (int x = 1; x + 1 < dog.cols; ++x)
      if (inside(x, y)) best = std::max(best, strength(x, y));
  if (best < o.min_contrast) return std::nullopt;
  int bx = -1, by = -1;
  double nearest = 1e30;
  for (int y = 1; y + 1 < dog.rows; ++y) {
    for (int x = 1; x + 1 < dog.cols; ++x) {
      const float v = strength(x, y);
      if (!inside(x, y) || v < 0.5f * best || v < o.min_contrast) continue;
      bool peak = true;
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) peak = peak && strength(x + i, y + j) <= v;
      if (!peak) continue;
      const double d = (x - px) * (x - px) + (y - py) * (y - py);
      if (d < nearest) nearest = d, bx = x, by = y;
    }
  }
  if (bx < 0) return std::nullopt;
  const float sign = dog.at<float>(by, bx) < 0 ? -1.0f : 1.0f;
  const auto at = [&](int x, int y) { return sign * dog.at<float>(y, x); };
  const double dx = vertex(at(bx - 1, by), at(bx, by), at(bx + 1, by));
  const double dy = vertex(at(bx, by - 1), at(bx, by), at(bx, by + 1));
  return Vec2{roi.x + bx + dx, roi.y + by + dy};
}

}  // namespace speechface::vision
