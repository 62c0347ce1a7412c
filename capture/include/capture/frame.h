// Frames as they leave a camera: pixels plus the metadata every consumer needs
// (libcamera's FrameMetadata: status, sequence, timestamp). Plain values; a
// Frame owns its pixels. Pixel data is always Mono8 or Rgb8 once a frame has
// left its device (Bayer, YUYV and MJPEG are converted on the device side).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace speechface::capture {

enum class PixelFormat : int { kInvalid = 0, kMono8 = 1, kRgb8 = 2 };
std::string_view to_string(PixelFormat f);
int channels(PixelFormat f);  // 1, 3, or 0 for invalid

enum class FrameStatus : int {
  kInvalid = 0,
  kOk = 1,          // complete and good
  kIncomplete = 2,  // arrived with missing data (lost packets): never used as good
  kMissing = 3,     // expected by sequence or time and never arrived
  kEnded = 4,       // the stream stopped (device gone, end of replay)
};
std::string_view to_string(FrameStatus s);

// An owned image, rows tightly packed.
struct Image {
  int width = 0;
  int height = 0;
  PixelFormat format = PixelFormat::kInvalid;
  std::vector<uint8_t> pixels;

  Image() = default;
  Image(int w, int h, PixelFormat f)
      : width(w), height(h), format(f), pixels(static_cast<size_t>(w) * h * channels(f), 0) {}
  size_t stride() const { return static_cast<size_t>(width) * channels(format); }
  bool empty() const { return pixels.empty(); }
  uint8_t* row(int y) { return pixels.data() + static_cast<size_t>(y) * stride(); }
  const uint8_t* row(int y) const { return pixels.data() + static_cast<size_t>(y) * stride(); }
};

struct FrameInfo {
  int camera = -1;        // index in the rig: 0 left, 1 right
  uint64_t sequence = 0;  // the device's frame counter (gaps mean drops)
  // CLOCK_MONOTONIC at capture: the device's timestamp on that clock where it
  // has one (DeviceClock), else stamped on arrival by our capture thread.
  int64_t t_ns = 0;
  int64_t device_t_ns = -1;  // the device's own timestamp, or -1 when it has none
  FrameStatus status = FrameStatus::kInvalid;
};

struct Frame {
  FrameInfo info;
  Image image;
};

// CLOCK_MONOTONIC now, in ns.
int64_t monotonic_ns();

}  // namespace speechface::capture
