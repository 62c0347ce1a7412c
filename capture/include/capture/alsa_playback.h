// ALSA playback of 16-bit mono audio (the live demo plays the speech back,
// delayed to match the face). Blocking writes, for a playback thread. The
// device starts with the first sample written, so that silence written first
// delays what follows by exactly its length (ALSA's default waits for a full
// buffer, 60 ms here, before it starts).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace speechface::capture {

class AlsaPlayback {
 public:
  // Throws with ALSA's message when the device cannot be opened.
  AlsaPlayback(const std::string& pcm, int rate_hz);
  ~AlsaPlayback();
  AlsaPlayback(const AlsaPlayback&) = delete;
  AlsaPlayback& operator=(const AlsaPlayback&) = delete;
  // Plays the samples (recovering from underruns); false when the device is gone.
  bool write(const int16_t* samples, size_t n);
  // Whether the device is playing (it has started and not run dry).
  bool running() const;
  // Times the device ran dry and was started again.
  uint64_t underruns() const { return underruns_; }
  // Samples written and not yet heard (ALSA's delay: 0 on a device without a clock).
  int64_t queued() const;

 private:
  void* pcm_ = nullptr;
  uint64_t underruns_ = 0;
};

}  // namespace speechface::capture
