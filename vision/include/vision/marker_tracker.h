// Marker tracking in one camera (§3.2): "the position of each marker was
// independently tracked by finding the maximum cross-correlation in a local
// region of interest centred on the marker's position in the preceding frame".
//
// Each marker's template is cut from the frame where it was placed (the first
// frame, from the operator's click). In every new frame the template is matched
// by normalised cross-correlation (OpenCV TM_CCOEFF_NORMED, so gain and offset
// changes of the lighting do not matter) inside a window of ±search_radius_px
// around the last position; the peak is refined to sub-pixel by a parabola in x
// and in y. The peak value is the confidence. A marker is marked lost when the
// confidence falls below `lost_below`, or when the best match lies on the
// border of the window (it moved further than the window allows, and a
// look-alike may be what matched); a lost marker is never moved again until it
// is placed again. A marker the operator says this camera cannot see (behind
// the nose, past the jaw's edge) is not visible: never tracked in this camera,
// until it is placed. Colour frames are matched on their grey image.
// Not thread-safe: one tracker per camera, used by one thread.
#pragma once

#include <memory>
#include <vector>

#include "capture/frame.h"
#include "vision/geometry.h"

namespace speechface::vision {

enum class MarkerState : int {
  kInvalid = 0,
  kUnplaced = 1,
  kTracking = 2,
  kLost = 3,
  kNotVisible = 4
};
const char* to_string(MarkerState s);

struct TrackerOptions {
  int template_radius_px = 8;  // template of (2r+1)² pixels around the marker
  // Largest motion between frames. Lips move up to ~300 mm/s (a fast jaw opening),
  // 5 mm per frame at 60 fps (§3): 12 px at the virtual rig's ~2 px/mm.
  int search_radius_px = 12;
  double lost_below = 0.6;  // NCC confidence under which a marker is lost
  void check() const;
};

struct MarkerObservation {
  Vec2 px;
  double confidence = 0;
  MarkerState state = MarkerState::kUnplaced;
};

class MarkerTracker {
 public:
  MarkerTracker(size_t marker_count, const TrackerOptions& options = {});
  ~MarkerTracker();
  MarkerTracker(MarkerTracker&&) noexcept;
  MarkerTracker& operator=(MarkerTracker&&) noexcept;

  // Places (or re-places) a marker at `px` in `frame`, taking its template there.
  // Throws when the template would leave the image.
  void place(size_t marker, const Vec2& px, const capture::Image& frame);
  // Marks a marker as one this camera cannot see; placing it undoes that.
  void set_not_visible(size_t marker);
  // Unplaced again: to be placed, or marked not visible, anew.
  void forget(size_t marker);
  // Tracks every placed, not lost marker into `frame`.
  void track(const capture::Image& frame);

  const std::vector<MarkerObservation>& observations() const;
  size_t size() const;
  const TrackerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace speechface::vision
