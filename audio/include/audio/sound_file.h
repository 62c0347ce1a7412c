// Sound files in and out (libsndfile) and sample-rate conversion (libsoxr).
// Any format libsndfile reads (WAV, FLAC, OGG, AIFF, ...) at any rate; the
// first channel is taken. Functions are reentrant.
#pragma once

#include <filesystem>
#include <span>
#include <vector>

namespace speechface::audio {

struct Waveform {
  std::vector<float> samples;  // full scale is ±1
  int sample_rate_hz = 0;
  double duration_s() const {
    return sample_rate_hz > 0 ? static_cast<double>(samples.size()) / sample_rate_hz : 0.0;
  }
};

// Reads the first channel at the file's own rate. Throws with a message that
// names the file on a missing, unreadable or empty file.
Waveform read_sound_file(const std::filesystem::path& path);

// Resamples with libsoxr at high quality (linear phase). Output length is
// round(n · to / from).
std::vector<float> resample(std::span<const float> samples, int from_hz, int to_hz);

// read_sound_file, then resampling to `rate_hz` when the file's rate differs.
Waveform read_speech(const std::filesystem::path& path, int rate_hz = 16000);

// Writes 16-bit PCM WAV (samples clipped to ±1). Throws when the file cannot be
// written completely (for example a full disk).
void write_wav(const std::filesystem::path& path, std::span<const float> samples, int rate_hz);

}  // namespace speechface::audio
