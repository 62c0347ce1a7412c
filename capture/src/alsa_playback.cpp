#include "capture/alsa_playback.h"

#include <alsa/asoundlib.h>

#include <cerrno>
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
  snd_pcm_sw_params_t* sw = nullptr;
  snd_pcm_sw_params_alloca(&sw);
  err = snd_pcm_sw_params_current(pcm, sw);
  if (err >= 0) err = snd_pcm_sw_params_set_start_threshold(pcm, sw, 1);
  if (err >= 0) err = snd_pcm_sw_params(pcm, sw);
  if (err < 0) {
    snd_pcm_close(pcm);
    throw std::runtime_error("alsa:" + name + ": cannot set when playback starts (" +
                             snd_strerror(err) + ")");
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
    if (w == -EPIPE) ++underruns_;
    if (w < 0) w = snd_pcm_recover(pcm, static_cast<int>(w), 1);
    if (w < 0) return false;
    samples += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

bool AlsaPlayback::running() const {
  return snd_pcm_state(static_cast<snd_pcm_t*>(pcm_)) == SND_PCM_STATE_RUNNING;
}

int64_t AlsaPlayback::queued() const {
  snd_pcm_sframes_t d = 0;
  if (snd_pcm_delay(static_cast<snd_pcm_t*>(pcm_), &d) < 0) return 0;
  return d;
}

}  // namespace speechface::capture
