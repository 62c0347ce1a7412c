// ALSA playback of 16-bit mono audio (the live demo plays the speech back,
// delayed to match the face). Blocking writes, for a playback thread.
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

 private:
  void* pcm_ = nullptr;
};

}  // namespace speechface::capture
