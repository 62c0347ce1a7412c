#include "capture/device_clock.h"

namespace speechface::capture {

DeviceClock::DeviceClock(int window, int64_t jump_ns) : window_(window), jump_ns_(jump_ns) {}

int64_t DeviceClock::host_time(int64_t device_ns, int64_t host_ns) {
  if (device_ns <= 0) return host_ns;
  const int64_t offset = host_ns - device_ns;
  const bool jumped = !minima_.empty() &&
                      (device_ns <= last_device_ns_ || offset - minima_.front().offset > jump_ns_ ||
                       minima_.front().offset - offset > jump_ns_);
  if (jumped) minima_.clear();
  last_device_ns_ = device_ns;
  // Sliding-window minimum: drop what the new sample beats, then what aged out.
  while (!minima_.empty() && minima_.back().offset >= offset) minima_.pop_back();
  minima_.push_back({index_, offset});
  while (minima_.front().index <= index_ - window_) minima_.pop_front();
  ++index_;
  return device_ns + minima_.front().offset;
}

}  // namespace speechface::capture
