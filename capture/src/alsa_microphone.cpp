#include "capture/alsa_microphone.h"

#include <alsa/asoundlib.h>
#include <soxr.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace speechface::capture {
namespace {

// A period of 4 ms at 16 kHz: a block's last sample waits at most that long to
// be read (with 16 ms periods it waited 8 ms on average, all of it live
// latency). The buffer stays 256 ms, so a loaded host has room before an overrun.
constexpr snd_pcm_uframes_t kPeriod = 64;
constexpr snd_pcm_uframes_t kBuffer = 4096;

class AlsaMicrophone : public Microphone {
 public:
  AlsaMicrophone(std::string pcm, MicrophoneSettings settings)
      : name_(std::move(pcm)), settings_(settings) {}
  ~AlsaMicrophone() override { stop(); }

  MicrophoneDescription description() const override {
    return {"alsa:" + name_, settings_.sample_rate_hz};
  }

  void start() override {
    const std::string where = "alsa:" + name_;
    int err = snd_pcm_open(&pcm_, name_.c_str(), SND_PCM_STREAM_CAPTURE, 0);
    if (err < 0) {
      pcm_ = nullptr;
      throw std::runtime_error(where + ": cannot open the capture device (" + snd_strerror(err) +
                               "); `speechface devices` lists the capture devices");
    }
    snd_pcm_hw_params_t* hw = nullptr;
    snd_pcm_hw_params_alloca(&hw);
    snd_pcm_hw_params_any(pcm_, hw);
    auto need = [&](int e, const char* what) {
      if (e < 0) throw std::runtime_error(where + ": " + what + " (" + snd_strerror(e) + ")");
    };
    need(snd_pcm_hw_params_set_access(pcm_, hw, SND_PCM_ACCESS_RW_INTERLEAVED),
         "interleaved access");
    need(snd_pcm_hw_params_set_format(pcm_, hw, SND_PCM_FORMAT_S16_LE), "16-bit samples (S16_LE)");
    unsigned channels = 1;
    if (snd_pcm_hw_params_set_channels(pcm_, hw, 1) < 0) {
      need(snd_pcm_hw_params_set_channels_first(pcm_, hw, &channels), "channels");
    }
    channels_ = channels;
    unsigned rate = static_cast<unsigned>(settings_.sample_rate_hz);
    need(snd_pcm_hw_params_set_rate_near(pcm_, hw, &rate, nullptr), "sample rate");
    device_rate_ = static_cast<int>(rate);
    snd_pcm_uframes_t period = kPeriod * static_cast<snd_pcm_uframes_t>(rate) / 16000;
    need(snd_pcm_hw_params_set_period_size_near(pcm_, hw, &period, nullptr), "period size");
    snd_pcm_uframes_t buffer = std::max(period * 4, kBuffer * rate / 16000);
    need(snd_pcm_hw_params_set_buffer_size_near(pcm_, hw, &buffer), "buffer size");
    need(snd_pcm_hw_params(pcm_, hw), "hardware parameters");
    period_ = period;
    if (static_cast<double>(period_) / device_rate_ > 1.0 / 60.0 + 1e-9) {
      throw std::runtime_error(where + ": the device's period (" + std::to_string(period_) +
                               " frames) is longer than 1/60 s");
    }
    interleaved_.resize(period_ * channels_);
    if (device_rate_ != settings_.sample_rate_hz) {
      soxr_error_t e = nullptr;
      const soxr_io_spec_t io = soxr_io_spec(SOXR_INT16_I, SOXR_INT16_I);
      const soxr_quality_spec_t q = soxr_quality_spec(SOXR_HQ, 0);
      soxr_ = soxr_create(device_rate_, settings_.sample_rate_hz, 1, &e, &io, &q, nullptr);
      if (e)
        throw std::runtime_error(where + ": cannot set up resampling (" + std::string(e) + ")");
    }
    need(snd_pcm_prepare(pcm_), "prepare");
    need(snd_pcm_start(pcm_), "start");
    epoch_ns_ = monotonic_ns();
    next_device_sample_ = 0;
    next_sample_ = 0;
  }

  GrabStatus read(AudioChunk& out, int timeout_ms) override {
    if (!pcm_) return GrabStatus::kEnded;
    if (settings_.pace) {
      const int64_t due = epoch_ns_ + (next_device_sample_ + static_cast<int64_t>(period_)) *
                                          1'000'000'000LL / device_rate_;
      const int64_t wait = due - monotonic_ns();
      if (wait > static_cast<int64_t>(timeout_ms) * 1'000'000) {
        std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
        return GrabStatus::kTimeout;
      }
      if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
    } else {
      const int ready = snd_pcm_wait(pcm_, timeout_ms);
      if (ready == 0) return GrabStatus::kTimeout;
      if (ready < 0 && !recover(ready)) return GrabStatus::kError;
    }
    snd_pcm_sframes_t got = snd_pcm_readi(pcm_, interleaved_.data(), period_);
    if (got < 0) {
      if (!recover(static_cast<int>(got))) return GrabStatus::kError;
      return GrabStatus::kTimeout;  // nothing this time; the gap is counted
    }
    if (got == 0) return GrabStatus::kTimeout;
    snd_pcm_sframes_t delay = 0;
    if (settings_.pace || snd_pcm_delay(pcm_, &delay) < 0) delay = 0;
    const int64_t t_first =
        settings_.pace
            ? epoch_ns_ + next_device_sample_ * 1'000'000'000LL / device_rate_
            : monotonic_ns() - (static_cast<int64_t>(got) + delay) * 1'000'000'000LL / device_rate_;
    if (recovered_) {
      // The span lost in the overrun or suspend, from the clock: a jump in the counter.
      const int64_t expected = epoch_ns_ + next_device_sample_ * 1'000'000'000LL / device_rate_;
      const int64_t lost =
          std::max<int64_t>(0, (t_first - expected) * device_rate_ / 1'000'000'000LL);
      next_device_sample_ += lost;
      next_sample_ += lost * settings_.sample_rate_hz / device_rate_;
      lost_.fetch_add(static_cast<uint64_t>(lost), std::memory_order_relaxed);
      recovered_ = false;
    } else if (!settings_.pace && next_device_sample_ == 0) {
      epoch_ns_ = t_first;  // the stream's own time origin
    }
    // First channel, then the rate the pipeline uses.
    mono_.resize(static_cast<size_t>(got));
    for (snd_pcm_sframes_t i = 0; i < got; ++i)
      mono_[static_cast<size_t>(i)] = interleaved_[static_cast<size_t>(i) * channels_];
    out.first_sample = next_sample_;
    out.t_ns = t_first;
    if (soxr_) {
      out.samples.resize(static_cast<size_t>(got) * settings_.sample_rate_hz / device_rate_ + 16);
      size_t idone = 0, odone = 0;
      soxr_process(soxr_, mono_.data(), mono_.size(), &idone, out.samples.data(),
                   out.samples.size(), &odone);
      out.samples.resize(odone);
    } else {
      out.samples.assign(mono_.begin(), mono_.end());
    }
    next_device_sample_ += got;
    next_sample_ += static_cast<int64_t>(out.samples.size());
    samples_.fetch_add(out.samples.size(), std::memory_order_relaxed);
    return GrabStatus::kFrame;
  }

  void stop() override {
    if (pcm_) {
      snd_pcm_drop(pcm_);
      snd_pcm_close(pcm_);
      pcm_ = nullptr;
    }
    if (soxr_) {
      soxr_delete(soxr_);
      soxr_ = nullptr;
    }
  }

  MicrophoneCounters counters() const override {
    MicrophoneCounters c;
    c.samples = samples_.load(std::memory_order_relaxed);
    c.xruns = xruns_.load(std::memory_order_relaxed);
    c.suspends = suspends_.load(std::memory_order_relaxed);
    c.lost_samples = lost_.load(std::memory_order_relaxed);
    return c;
  }
  std::string last_error() const override { return error_; }

 private:
  // Overrun and suspend recovery; false when the device is gone.
  bool recover(int err) {
    if (err == -EPIPE) {
      xruns_.fetch_add(1, std::memory_order_relaxed);
      if (snd_pcm_prepare(pcm_) < 0 || snd_pcm_start(pcm_) < 0) return fail(err);
      recovered_ = true;
      return true;
    }
    if (err == -ESTRPIPE) {
      suspends_.fetch_add(1, std::memory_order_relaxed);
      int r;
      while ((r = snd_pcm_resume(pcm_)) == -EAGAIN)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (r < 0 && (snd_pcm_prepare(pcm_) < 0 || snd_pcm_start(pcm_) < 0)) return fail(err);
      recovered_ = true;
      return true;
    }
    if (err == -EAGAIN || err == -EINTR) return true;
    return fail(err);
  }
  bool fail(int err) {
    error_ = "alsa:" + name_ + ": " + snd_strerror(err);
    return false;
  }

  std::string name_;
  MicrophoneSettings settings_;
  snd_pcm_t* pcm_ = nullptr;
  soxr_t soxr_ = nullptr;
  unsigned channels_ = 1;
  int device_rate_ = 16000;
  snd_pcm_uframes_t period_ = kPeriod;
  std::vector<int16_t> interleaved_, mono_;
  int64_t epoch_ns_ = 0;
  int64_t next_device_sample_ = 0;
  int64_t next_sample_ = 0;
  bool recovered_ = false;
  std::atomic<uint64_t> samples_{0}, xruns_{0}, suspends_{0}, lost_{0};
  std::string error_;
};

}  // namespace

std::vector<AlsaDeviceInfo> list_alsa_capture_devices() {
  std::vector<AlsaDeviceInfo> out;
  void** hints = nullptr;
  if (snd_device_name_hint(-1, "pcm", &hints) < 0) return out;
  for (void** h = hints; *h; ++h) {
    char* name = snd_device_name_get_hint(*h, "NAME");
    char* desc = snd_device_name_get_hint(*h, "DESC");
    char* io = snd_device_name_get_hint(*h, "IOID");
    if (name && (!io || std::string(io) == "Input")) {
      std::string d = desc ? desc : "";
      for (char& c : d) {
        if (c == '\n') c = ' ';
      }
      out.push_back({name, d});
    }
    free(name);
    free(desc);
    free(io);
  }
  snd_device_name_free_hint(hints);
  return out;
}

std::unique_ptr<Microphone> make_alsa_microphone(const std::string& pcm,
                                                 const MicrophoneSettings& settings) {
  return std::make_unique<AlsaMicrophone>(pcm, settings);
}

}  // namespace speechface::capture
