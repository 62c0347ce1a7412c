#include "capture/alsa_playback.h"

#include <alsa/asoundlib.h>

#include <stdexcept>

namespace speechface::capture {

AlsaPlayback::AlsaPlayback(const std::string& name, int rate_hz) {
  snd_pcm_t* pcm = nullptr;
  int err = snd_pcm_open(&pcm, name.c_str(), SND_PCM_STREAM_PLAYBACK, 0);
  if (err < 0)
    throw std::runtime_error("alsa:" + name + ": no audio output (" + snd_strerror(err) + ")");
  err = snd_pcm_set_params(pcm, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 1,
                           static_cast<unsigned>(rate_hz), 1, 60000);
  if (err < 0) {
    snd_pcm_close(pcm);
    throw std::runtime_error("alsa:" + name + ": cannot play 16 kHz mono (" + snd_strerror(err) +
                             ")");
  }
  pcm_ = pcm;
}

AlsaPlayback::~AlsaPlayback() {
  if (pcm_) {
    snd_pcm_drain(static_cast<snd_pcm_t*>(pcm_));
    snd_pcm_close(static_cast<snd_pcm_t*>(pcm_));
  }
}

bool AlsaPlayback::write(const int16_t* samples, size_t n) {
  auto* pcm = static_cast<snd_pcm_t*>(pcm_);
  while (n > 0) {
    snd_pcm_sframes_t w = snd_pcm_writei(pcm, samples, n);
    if (w < 0) w = snd_pcm_recover(pcm, static_cast<int>(w), 1);
    if (w < 0) return false;
    samples += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

}  // namespace speechface::capture
