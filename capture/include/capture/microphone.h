// A microphone (ALSA, or the simulated speaker). The capture thread calls
// read() in a loop; set-up throws, read() returns a status.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "capture/camera.h"
#include "capture/take.h"

namespace speechface::capture {

struct AudioChunk {
  int64_t first_sample = 0;  // the device's running sample counter (gaps = lost samples)
  int64_t t_ns = 0;          // CLOCK_MONOTONIC of the first sample
  std::vector<int16_t> samples;
};

struct MicrophoneCounters {
  uint64_t samples = 0;
  uint64_t xruns = 0;         // overruns recovered
  uint64_t suspends = 0;      // suspends recovered
  uint64_t lost_samples = 0;  // measured span of the overruns and suspends, never filled in
};

class Microphone {
 public:
  virtual ~Microphone() = default;
  virtual MicrophoneDescription description() const = 0;
  virtual void start() = 0;
  // Up to one period (at most 1/60 s) of samples into `out`, reusing its buffer.
  virtual GrabStatus read(AudioChunk& out, int timeout_ms) = 0;
  virtual void stop() = 0;
  virtual MicrophoneCounters counters() const = 0;
  virtual std::string last_error() const = 0;
};

}  // namespace speechface::capture
