#include "vision/marker_tracker.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>
#include <string>

#include "image_convert.h"

namespace speechface::vision {

const char* to_string(MarkerState s) {
  switch (s) {
    case MarkerState::kUnplaced:
      return "unplaced";
    case MarkerState::kTracking:
      return "tracking";
    case MarkerState::kLost:
      return "lost";
    case MarkerState::kNotVisible:
      return "not_visible";
    default:
      return "invalid";
  }
}

void TrackerOptions::check() const {
  if (template_radius_px < 2 || search_radius_px < 1) {
    throw std::invalid_argument("tracker: template radius >= 2 and search radius >= 1 px");
  }
  if (!(lost_below > 0 && lost_below < 1)) {
    throw std::invalid_argument("tracker: lost_below must be in (0, 1)");
  }
}

struct MarkerTracker::Impl {
  TrackerOptions options;
  std::vector<MarkerObservation> obs;
  std::vector<cv::Mat> templates;
  std::vector<Vec2> offsets;  // placed position minus the template's centre pixel
  cv::Mat grey_storage;
  cv::Mat result;
};

MarkerTracker::MarkerTracker(size_t marker_count, const TrackerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.check();
  impl_->options = options;
  impl_->obs.resize(marker_count);
  impl_->templates.resize(marker_count);
  impl_->offsets.resize(marker_count);
}

MarkerTracker::~MarkerTracker() = default;
MarkerTracker::MarkerTracker(MarkerTracker&&) noexcept = default;
MarkerTracker& MarkerTracker::operator=(MarkerTracker&&) noexcept = default;

const std::vector<MarkerObservation>& MarkerTracker::observations() const {
  return impl_->obs;
}
size_t MarkerTracker::size() const {
  return impl_->obs.size();
}
const TrackerOptions& MarkerTracker::options() const {
  return impl_->options;
}

void MarkerTracker::place(size_t marker, const Vec2& px, const capture::Image& frame) {
  if (marker >= impl_->obs.size()) throw std::out_of_range("marker index out of range");
  const cv::Mat grey = detail::grey_of(frame, impl_->grey_storage);
  const int r = impl_->options.template_radius_px;
  const int x = static_cast<int>(std::lround(px.x)), y = static_cast<int>(std::lround(px.y));
  const cv::Rect box(x - r, y - r, 2 * r + 1, 2 * r + 1);
  if ((box & cv::Rect(0, 0, grey.cols, grey.rows)) != box) {
    throw std::invalid_argument("marker " + std::to_string(marker) +
                                " is too close to the image border to take its template");
  }
  impl_->templates[marker] = grey(box).clone();
  impl_->offsets[marker] = {px.x - x, px.y - y};
  impl_->obs[marker] = {px, 1.0, MarkerState::kTracking};
}

void MarkerTracker::set_not_visible(size_t marker) {
  if (marker >= impl_->obs.size()) throw std::out_of_range("marker index out of range");
  impl_->templates[marker].release();
  impl_->obs[marker] = {{}, 0.0, MarkerState::kNotVisible};
}

void MarkerTracker::forget(size_t marker) {
  if (marker >= impl_->obs.size()) throw std::out_of_range("marker index out of range");
  impl_->templates[marker].release();
  impl_->obs[marker] = {};
}

namespace {

// Offset of a parabola's vertex through (-1, a), (0, b), (1, c).
double parabola_peak(double a, double b, double c) {
  const double d = a - 2 * b + c;
  return d < 0 ? 0.5 * (a - c) / d : 0.0;
}

}  // namespace

void MarkerTracker::track(const capture::Image& frame) {
  Impl& s = *impl_;
  const cv::Mat grey = detail::grey_of(frame, s.grey_storage);
  const int r = s.options.template_radius_px;
  const int w = s.options.search_radius_px;
  const cv::Rect image(0, 0, grey.cols, grey.rows);
  for (size_t m = 0; m < s.obs.size(); ++m) {
    MarkerObservation& o = s.obs[m];
    if (o.state != MarkerState::kTracking) continue;
    const Vec2 centre{o.px.x - s.offsets[m].x, o.px.y - s.offsets[m].y};
    const int x = static_cast<int>(std::lround(centre.x)),
              y = static_cast<int>(std::lround(centre.y));
    const cv::Rect wanted(x - r - w, y - r - w, 2 * (r + w) + 1, 2 * (r + w) + 1);
    const cv::Rect roi = wanted & image;
    if (roi.width < 2 * r + 3 || roi.height < 2 * r + 3) {
      o.state = MarkerState::kLost;
      o.confidence = 0;
      continue;
    }
    cv::matchTemplate(grey(roi), s.templates[m], s.result, cv::TM_CCOEFF_NORMED);
    double best = 0;
    cv::Point at;
    cv::minMaxLoc(s.result, nullptr, &best, nullptr, &at);
    o.confidence = best;
    const bool on_border =
        at.x == 0 || at.y == 0 || at.x == s.result.cols - 1 || at.y == s.result.rows - 1;
    if (best < s.options.lost_below || on_border) {
      o.state = MarkerState::kLost;
      continue;
    }
    const auto v = [&](int dx, int dy) {
      return static_cast<double>(s.result.at<float>(at.y + dy, at.x + dx));
    };
    const double dx = parabola_peak(v(-1, 0), v(0, 0), v(1, 0));
    const double dy = parabola_peak(v(0, -1), v(0, 0), v(0, 1));
    // Template centre = match corner + r, in image coordinates.
    o.px = {roi.x + at.x + dx + r + s.offsets[m].x, roi.y + at.y + dy + r + s.offsets[m].y};
  }
}

}  // namespace speechface::vision
