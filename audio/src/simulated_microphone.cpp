#include "audio/simulated_microphone.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace speechface::audio {

SpeakerTimeline::SpeakerTimeline(const std::vector<std::string>& sentences, double pause_s,
                                 unsigned seed, int cycles) {
  if (sentences.empty())
    throw std::invalid_argument("the simulated speaker needs sentences to say");
  if (cycles < 1)
    throw std::invalid_argument("the simulated speaker says the script at least once");
  const auto pause = static_cast<int64_t>(pause_s * 16000);
  int r = 1;
  for (int c = 0; c < cycles; ++c) {
    for (size_t i = 0; i < sentences.size(); ++i) {
      TimelineSentence s;
      s.text = sentences[i];
      s.sentence = static_cast<int>(i);
      s.cycle = c;
      s.first_sample = length_ + pause;
      s.take = simulate_take(s.text, repetition_style(r++, seed));
      length_ = s.first_sample + static_cast<int64_t>(s.take.audio.size());
      sentences_.push_back(std::move(s));
    }
  }
}

const TimelineSentence* SpeakerTimeline::at(int64_t sample, int64_t* offset) const {
  const int64_t s = ((sample % length_) + length_) % length_;
  for (const auto& sent : sentences_) {
    const int64_t o = s - sent.first_sample;
    if (o >= 0 && o < static_cast<int64_t>(sent.take.audio.size())) {
      *offset = o;
      return &sent;
    }
  }
  return nullptr;
}

void SpeakerTimeline::samples(int64_t first, int64_t n, int16_t* out) const {
  for (int64_t i = 0; i < n; ++i) {
    int64_t o = 0;
    const TimelineSentence* s = at(first + i, &o);
    const float v = s ? s->take.audio[static_cast<size_t>(o)] : 0.0f;
    out[i] = static_cast<int16_t>(std::clamp(std::lround(v * 32767.0f), -32768L, 32767L));
  }
}

std::array<double, 4> SpeakerTimeline::lips_at(double t_s) const {
  int64_t o = 0;
  const TimelineSentence* s = at(static_cast<int64_t>(std::floor(t_s * 16000)), &o);
  if (!s) return {0, 0, 0, 0};
  const SimulatedTake& take = s->take;
  const double local = static_cast<double>(o) / 16000.0 * kTrajectoryRateHz;
  const auto k = std::min(static_cast<size_t>(local), take.t_s.size() - 1);
  const size_t k1 = std::min(k + 1, take.t_s.size() - 1);
  const double w = local - static_cast<double>(k);
  std::array<double, 4> v{};
  for (size_t p = 0; p < 4; ++p) {
    v[p] = (1 - w) * take.lips_mm.at(k, p) + w * take.lips_mm.at(k1, p);
  }
  return v;
}

std::string SpeakerTimeline::sentence_at(double t_s) const {
  int64_t o = 0;
  const TimelineSentence* s = at(static_cast<int64_t>(std::floor(t_s * 16000)), &o);
  return s ? s->text : std::string();
}

SimulatedMicrophone::SimulatedMicrophone(std::shared_ptr<const SpeakerTimeline> timeline,
                                         std::shared_ptr<std::atomic<int64_t>> epoch, bool realtime)
    : timeline_(std::move(timeline)),
      epoch_(epoch ? std::move(epoch) : std::make_shared<std::atomic<int64_t>>(0)),
      realtime_(realtime) {}

capture::MicrophoneDescription SimulatedMicrophone::description() const {
  return {"virtual:speaker", timeline_->sample_rate_hz()};
}

void SimulatedMicrophone::start() {
  int64_t unset = 0;
  epoch_->compare_exchange_strong(unset, capture::monotonic_ns());
  epoch_ns_ = epoch_->load();
  next_sample_ = 0;
  running_ = true;
}

void SimulatedMicrophone::stop() {
  running_ = false;
}

capture::GrabStatus SimulatedMicrophone::read(capture::AudioChunk& out, int timeout_ms) {
  if (!running_) return capture::GrabStatus::kEnded;
  constexpr int64_t kPeriod = 256;  // 16 ms at 16 kHz: under 1/60 s
  const int rate = timeline_->sample_rate_hz();
  const int64_t due = epoch_ns_ + (next_sample_ + kPeriod) * 1'000'000'000LL / rate;
  if (realtime_) {
    const int64_t now = capture::monotonic_ns();
    if (due - now > static_cast<int64_t>(timeout_ms) * 1'000'000) {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return capture::GrabStatus::kTimeout;
    }
    if (due > now) std::this_thread::sleep_for(std::chrono::nanoseconds(due - now));
  }
  out.first_sample = next_sample_;
  out.t_ns = epoch_ns_ + next_sample_ * 1'000'000'000LL / rate;
  out.samples.resize(kPeriod);
  timeline_->samples(next_sample_, kPeriod, out.samples.data());
  next_sample_ += kPeriod;
  samples_.fetch_add(kPeriod, std::memory_order_relaxed);
  return capture::GrabStatus::kFrame;
}

capture::MicrophoneCounters SimulatedMicrophone::counters() const {
  capture::MicrophoneCounters c;
  c.samples = samples_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace speechface::audio
