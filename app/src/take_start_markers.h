// Where the live tracker has the markers on a take's first frame pair: where
// the take's own tracking starts from (its init.csv), so that the operator's
// placement in the panel carries over to every take recorded after it.
//
// Before the recording starts, arm() with the ring's next slot: from there
// the vision worker tracks every slot in order (next_wanted()) and hands each
// in (tracked()); once the recorder says which slot the take began on
// (began_at()), the first slot from there with both pictures gives the result.
// A worker that could not follow every slot (it fell more than the ring
// behind) gives none. Not thread-safe: LiveSession holds its lock.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "vision/marker_init.h"
#include "vision/marker_tracker.h"

namespace speechface::app {

class TakeStartMarkers {
 public:
  void arm(int64_t from_slot);
  void began_at(int64_t first_slot);
  // The slot the vision worker must track next, or -1 when the newest will do.
  int64_t next_wanted() const { return next_; }
  // A slot tracked: the markers in the left and the right camera, and whether
  // the slot had both pictures.
  void tracked(int64_t slot, const std::vector<vision::MarkerObservation>& left,
               const std::vector<vision::MarkerObservation>& right, bool both);
  // The markers tracked (kTracking) on the take's first pair; nullopt until
  // known, and when it cannot be.
  const std::optional<vision::MarkerInit>& result() const { return result_; }
  void reset();

 private:
  void resolve();

  int64_t next_ = -1, first_ = -1;
  std::map<int64_t, vision::MarkerInit> pairs_;  // complete slots tracked since arm()
  std::optional<vision::MarkerInit> result_;
};

}  // namespace speechface::app
