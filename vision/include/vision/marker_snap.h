// Where the operator meant to click: the centre of the marker nearest a click.
// A click on a camera view shown at half size is off by a pixel or two of the
// image, and the tracker would follow that offset for the whole take; so a
// click is moved to the centre of the marker-sized blob (dark or bright) within
// `search_radius_px`, found as the extremum of a difference of Gaussians
// (centre sigma r/2, surround sigma 2r for a marker of radius r) refined to
// sub-pixel by a parabola. Where no blob stands out of the skin (contrast under
// `min_contrast` grey levels), the click stays as it is.
#pragma once

#include <optional>

#include "capture/frame.h"
#include "vision/geometry.h"

namespace speechface::vision {

struct SnapOptions {
  double marker_radius_px = 5;  // the virtual rig's markers: 2.5 mm at 500 mm, f = 1000 px
  double search_radius_px = 6;
  double min_contrast = 6;  // grey levels between the blob and its surround
};

// The marker centre near `click`, or nothing when there is no marker there.
std::optional<Vec2> snap_to_marker(const capture::Image& frame, const Vec2& click,
                                   const SnapOptions& options = {});

}  // namespace speechface::vision
