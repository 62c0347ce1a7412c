// ALSA capture devices.
//
// S16_LE mono at 16 kHz (§3.1); when the device cannot do 16 kHz it runs at
// its own rate and is resampled with libsoxr (streaming). Periods of 256
// frames (16 ms, under 1/60 s). Overruns (xruns) and suspends are recovered;
// the span they cost is measured from the capture clock and recorded as a jump
// in the sample counter (counters().lost_samples), never filled in. `pace`
// makes read() keep real time for devices that run faster (ALSA's null and
// file plugins, used to test without a sound card).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "capture/microphone.h"

namespace speechface::capture {

struct MicrophoneSettings {
  int sample_rate_hz = 16000;  // §3.1
  bool pace = false;
};

struct AlsaDeviceInfo {
  std::string name;  // what to pass as alsa:<name>
  std::string description;
};

std::vector<AlsaDeviceInfo> list_alsa_capture_devices();

std::unique_ptr<Microphone> make_alsa_microphone(const std::string& pcm,
                                                 const MicrophoneSettings& settings);

}  // namespace speechface::capture
