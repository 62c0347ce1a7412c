#include "take_start_markers.h"

namespace speechface::app {

void TakeStartMarkers::arm(int64_t from_slot) {
  reset();
  next_ = from_slot;
}

void TakeStartMarkers::began_at(int64_t first_slot) {
  first_ = first_slot;
  resolve();
}

void TakeStartMarkers::tracked(int64_t slot, const std::vector<vision::MarkerObservation>& left,
                               const std::vector<vision::MarkerObservation>& right, bool both) {
  if (next_ < 0 || slot < next_) return;
  if (slot > next_) {  // a slot went by untracked: the take's first pair may be among them
    reset();
    return;
  }
  if (both) {
    const std::vector<vision::MarkerObservation>* views[2] = {&left, &right};
    vision::MarkerInit& init = pairs_[slot];
    for (int c = 0; c < 2; ++c) {
      const auto& view = *views[c];
      init.positions[c].assign(view.size(), std::nullopt);
      for (size_t m = 0; m < view.size(); ++m)
        if (view[m].state == vision::MarkerState::kTracking) init.positions[c][m] = view[m].px;
    }
  }
  next_ = slot + 1;
  resolve();
}

void TakeStartMarkers::resolve() {
  if (first_ < 0 || next_ < 0) return;
  const auto it = pairs_.lower_bound(first_);
  if (it == pairs_.end()) return;  // the take's first pair is not tracked yet
  result_ = it->second;
  next_ = -1;
  pairs_.clear();
}

void TakeStartMarkers::reset() {
  next_ = first_ = -1;
  pairs_.clear();
  result_.reset();
}

}  // namespace speechface::app
