// Where a marker clicked in one view is in the other, so that the operator
// checks and accepts it instead of clicking each marker twice. The marker is
// on the ray through its click in the first view; how far along it comes from
// the face placed so far: with three rigid markers in both views, from the head
// pose and the marker set's typical position of this marker in the head
// (MarkerSet's neutral_in_head_mm: a real face differs by millimetres, which
// move the point along the ray by about half a pixel each on the paper's
// rig); with fewer, from the median depth of the markers placed. Along the
// ray, within 15 mm of that (60 mm from the median depth), the marker centre
// in the second view's picture nearest the expected point and on the ray
// (its triangulation's residual within a pixel) is the suggestion; nothing is
// suggested where there is none. Reentrant.
#pragma once

#include <optional>
#include <vector>

#include "capture/frame.h"
#include "vision/marker_set.h"
#include "vision/marker_snap.h"
#include "vision/marker_tracker.h"
#include "vision/stereo_calibration.h"

namespace speechface::vision {

// `left`, `right`: each camera's observations; `frame`: camera `camera`'s
// picture.
// Empty unless `marker` is tracked in the other camera and some other marker
// is tracked in both.
std::optional<Vec2> suggest_in_second_view(const MarkerSet& set,
                                           const StereoCalibration& calibration,
                                           const std::vector<MarkerObservation>& left,
                                           const std::vector<MarkerObservation>& right, int camera,
                                           int marker, const capture::Image& frame,
                                           const SnapOptions& snap = {});

}  // namespace speechface::vision
