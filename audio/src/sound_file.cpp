#include "audio/sound_file.h"

#include <sndfile.h>
#include <soxr.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace speechface::audio {
namespace {

struct SndfileCloser {
  void operator()(SNDFILE* f) const { sf_close(f); }
};
using SndfileHandle = std::unique_ptr<SNDFILE, SndfileCloser>;

}  // namespace

Waveform read_sound_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error(path.string() + ": no such file");
  }
  SF_INFO info{};
  SndfileHandle file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) {
    throw std::runtime_error(path.string() + ": cannot read as sound (" + sf_strerror(nullptr) +
                             "); use WAV, FLAC, OGG or another format libsndfile reads");
  }
  if (info.frames <= 0 || info.channels <= 0) {
    throw std::runtime_error(path.string() + ": the sound file has no samples");
  }
  std::vector<float> interleaved(static_cast<size_t>(info.frames) * info.channels);
  const sf_count_t got = sf_readf_float(file.get(), interleaved.data(), info.frames);
  if (got <= 0) {
    throw std::runtime_error(path.string() + ": reading the samples failed (" +
                             sf_strerror(file.get()) + ")");
  }
  Waveform out;
  out.sample_rate_hz = info.samplerate;
  out.samples.resize(static_cast<size_t>(got));
  for (sf_count_t i = 0; i < got; ++i) {
    out.samples[static_cast<size_t>(i)] = interleaved[static_cast<size_t>(i * info.channels)];
  }
  return out;
}

std::vector<float> resample(std::span<const float> samples, int from_hz, int to_hz) {
  if (from_hz <= 0 || to_hz <= 0) throw std::invalid_argument("resample: rates must be positive");
  if (from_hz == to_hz) return {samples.begin(), samples.end()};
  const auto out_len = static_cast<size_t>(
      std::llround(static_cast<double>(samples.size()) * to_hz / static_cast<double>(from_hz)));
  std::vector<float> out(out_len);
  const soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT32_I, SOXR_FLOAT32_I);
  const soxr_quality_spec_t quality = soxr_quality_spec(SOXR_HQ, 0);
  size_t done = 0;
  const soxr_error_t err = soxr_oneshot(from_hz, to_hz, 1, samples.data(), samples.size(), nullptr,
                                        out.data(), out.size(), &done, &io, &quality, nullptr);
  if (err) throw std::runtime_error(std::string("resampling failed: ") + soxr_strerror(err));
  out.resize(done);
  out.resize(out_len, 0.0f);  // soxr may hold back the last few samples of the tail
  return out;
}

Waveform read_speech(const std::filesystem::path& path, int rate_hz) {
  Waveform in = read_sound_file(path);
  if (in.sample_rate_hz == rate_hz) return in;
  Waveform out;
  out.samples = resample(in.samples, in.sample_rate_hz, rate_hz);
  out.sample_rate_hz = rate_hz;
  return out;
}

void write_wav(const std::filesystem::path& path, std::span<const float> samples, int rate_hz) {
  SF_INFO info{};
  info.samplerate = rate_hz;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SndfileHandle file(sf_open(path.c_str(), SFM_WRITE, &info));
  if (!file) {
    throw std::runtime_error(path.string() + ": cannot create (" + sf_strerror(nullptr) + ")");
  }
  sf_command(file.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
  const auto n = static_cast<sf_count_t>(samples.size());
  if (sf_writef_float(file.get(), samples.data(), n) != n) {
    throw std::runtime_error(path.string() + ": writing failed (" + sf_strerror(file.get()) +
                             "); is the disk full?");
  }
  if (sf_close(file.release()) != 0) {
    throw std::runtime_error(path.string() + ": closing failed; is the disk full?");
  }
}

}  // namespace speechface::audio
