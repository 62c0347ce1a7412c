#include "playback_delay.h"

#include <algorithm>

namespace speechface::app {

void restore_playback_delay(std::deque<int16_t>& pending, int64_t device_queued, int64_t delay) {
  const int64_t short_by = delay - device_queued - static_cast<int64_t>(pending.size());
  if (short_by > 0) {
    pending.insert(pending.begin(), static_cast<size_t>(short_by), int16_t{0});
  } else {
    const auto cut = std::min<int64_t>(-short_by, static_cast<int64_t>(pending.size()));
    pending.erase(pending.begin(), pending.begin() + cut);
  }
}

}  // namespace speechface::app
