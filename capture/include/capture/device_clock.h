// A camera's own frame timestamps on the host clock. A frame reaches the host
// at its device time plus a fixed clock offset plus a transfer delay that is
// never negative and varies from frame to frame (packets queued on the wire,
// the receiving thread scheduled late). Pairing the two cameras by arrival
// time takes that jitter in; a loaded host delays one camera's frame by more
// than half a period and splits a pair. The smallest host − device difference
// over a sliding window is the offset with the least delay (the minimum-delay
// filter of network clock synchronisation), so device time plus that minimum
// is the frame's time on the host clock without the jitter. The window follows
// slow drift between the clocks; a device clock that jumps (a camera reset)
// starts it again. Not thread-safe: one camera's grab thread.
#pragma once

#include <cstdint>
#include <deque>

namespace speechface::capture {

class DeviceClock {
 public:
  // window: frames the minimum is taken over (2 s at 60 fps); jump_ns: a
  // change of host − device beyond this is a clock jump, not delay.
  explicit DeviceClock(int window = 120, int64_t jump_ns = 250'000'000);

  // The host time of a frame with device timestamp device_ns that arrived at
  // host_ns (both ns; the host clock's). A device that has no timestamp
  // (device_ns <= 0) gets its arrival time.
  int64_t host_time(int64_t device_ns, int64_t host_ns);

 private:
  struct Sample {
    int64_t index;
    int64_t offset;  // host − device
  };
  int window_;
  int64_t jump_ns_;
  int64_t index_ = 0;
  int64_t last_device_ns_ = 0;
  std::deque<Sample> minima_;  // increasing offsets: the window's minimum first
};

}  // namespace speechface::capture
