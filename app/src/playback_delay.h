// Keeping the live demo's sound behind by as much as the face lags it, when the
// output has run dry (the playback thread was held up and the device played
// out everything it had): the delay it held is gone and is put back here.
#pragma once

#include <cstdint>
#include <deque>

namespace speechface::app {

// Makes what is queued for the output, in `pending` (not yet written) and in
// the device (`device_queued` samples), `delay` samples again: silence goes in
// at the front of `pending`, or its oldest samples are dropped (never more than
// it holds: what the device has is out of reach).
void restore_playback_delay(std::deque<int16_t>& pending, int64_t device_queued, int64_t delay);

}  // namespace speechface::app
