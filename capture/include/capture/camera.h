// A camera, whatever its backend (Aravis, V4L2, replay, the virtual rig).
// The application's capture thread calls grab() in a loop; everything else is
// set-up. grab() reuses the caller's Frame buffers (no allocation once they
// have the right size), never logs and returns a status instead of throwing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "capture/frame.h"
#include "capture/take.h"

namespace speechface::capture {

struct CameraSettings {
  int width = 0;  // 0: the device's full sensor or default
  int height = 0;
  int offset_x = 0;  // region of interest
  int offset_y = 0;
  double fps = 60.0;          // §3: 60 frames per second
  double exposure_us = -1.0;  // < 0: leave the device's setting
  double gain_db = -1.0;      // < 0: leave the device's setting
  std::string pixel_format;  // "" picks one: Mono8, RGB8, Bayer*8 (Aravis); GREY, YUYV, MJPG (V4L2)
  bool external_trigger = false;
  bool packet_resend = true;  // GigE Vision: ask for lost packets again
  int buffers = 16;           // pre-allocated stream buffers
  bool realtime = true;       // replay and virtual cameras: pace at the recorded rate
};

// Counters since start(); read from any thread.
struct CameraCounters {
  uint64_t completed = 0;      // good frames delivered
  uint64_t incomplete = 0;     // frames with lost data (never delivered as good)
  uint64_t sequence_gaps = 0;  // frames the sequence numbers say never came
  uint64_t timeouts = 0;
  uint64_t underruns = 0;        // the device had no free buffer
  uint64_t missing_packets = 0;  // GigE Vision
  uint64_t resent_packets = 0;   // GigE Vision
};

enum class GrabStatus : int { kInvalid = 0, kFrame = 1, kTimeout = 2, kEnded = 3, kError = 4 };

// Exposure and gain of a streaming camera: the operator's controls.
struct ExposureGain {
  double exposure_us = -1.0;  // < 0: unknown, or (when setting) leave it
  double gain = -1.0;         // in the camera's gain unit (ExposureGainRanges)
};

// What one control takes; max < min: the camera has no such control.
struct ControlRange {
  double min = 0, max = -1;
  bool available() const { return max >= min; }
};

// What a camera's exposure and gain take, known after start().
struct ExposureGainRanges {
  ControlRange exposure_us, gain;
  // "dB" for GigE / USB3 Vision and the virtual rig; V4L2 gain is in the
  // driver's own steps, which have no unit.
  std::string gain_unit = "dB";
};

class Camera {
 public:
  virtual ~Camera() = default;
  // Valid after start(): the id and the negotiated size, format and rate.
  virtual CameraDescription description() const = 0;
  // Opens and configures the device and starts streaming; throws on failure
  // with a message that says what to do.
  virtual void start() = 0;
  // The next frame, waiting up to `timeout_ms`. kFrame fills `out` (status
  // kOk or kIncomplete); kEnded/kError mean the stream is over (last_error()).
  virtual GrabStatus grab(Frame& out, int timeout_ms) = 0;
  virtual void stop() = 0;
  virtual CameraCounters counters() const = 0;
  virtual std::string last_error() const = 0;
  // Sets exposure and/or gain while streaming, from any thread. Returns "" when
  // done, else why not (for the operator); cameras without the controls say so.
  virtual std::string set_exposure_gain(const ExposureGain&) {
    return description().id + ": exposure and gain cannot be changed on this camera";
  }
  // What is in effect, as the camera reported it after start() or the last set.
  virtual ExposureGain exposure_gain() const { return {}; }
  virtual ExposureGainRanges exposure_gain_ranges() const { return {}; }
};

}  // namespace speechface::capture
