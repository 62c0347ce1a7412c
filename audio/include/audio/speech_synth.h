// Synthetic speech with phoneme timing, from espeak-ng: the voice of the
// simulated rig and of the built-in demo corpus. espeak-ng is a process-wide
// singleton; calls are serialised internally, so this is thread-safe (but one
// synthesis runs at a time).
#pragma once

#include <string>
#include <vector>

#include "audio/sound_file.h"

namespace speechface::audio {

struct PhonemeEvent {
  std::string phoneme;  // espeak-ng mnemonic, e.g. "p", "i:", "aI", "_:" (pause)
  double start_s = 0.0;
  double end_s = 0.0;
};

struct SynthesisOptions {
  std::string voice = "en-us+f3";  // §4: a female speaker
  int words_per_minute = 160;
  int pitch = 50;        // espeak-ng 0..100
  int pitch_range = 50;  // espeak-ng 0..100
  void check() const;
};

struct SynthesisResult {
  Waveform audio;  // espeak-ng's own rate (22050 Hz)
  std::vector<PhonemeEvent> phonemes;
};

// Throws when espeak-ng or the voice is not available (install espeak-ng-data).
SynthesisResult synthesize_speech(const std::string& text, const SynthesisOptions& options = {});

}  // namespace speechface::audio
