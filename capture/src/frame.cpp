#include "capture/frame.h"

#include <time.h>

namespace speechface::capture {

std::string_view to_string(PixelFormat f) {
  switch (f) {
    case PixelFormat::kMono8:
      return "mono8";
    case PixelFormat::kRgb8:
      return "rgb8";
    default:
      return "invalid";
  }
}

int channels(PixelFormat f) {
  switch (f) {
    case PixelFormat::kMono8:
      return 1;
    case PixelFormat::kRgb8:
      return 3;
    default:
      return 0;
  }
}

std::string_view to_string(FrameStatus s) {
  switch (s) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kIncomplete:
      return "incomplete";
    case FrameStatus::kMissing:
      return "missing";
    case FrameStatus::kEnded:
      return "ended";
    default:
      return "invalid";
  }
}

int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace speechface::capture
