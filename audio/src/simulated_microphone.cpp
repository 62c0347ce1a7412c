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
  // The articulation of every saying (with its own variation, as in its take),
  // placed on the timeline, and the neutral face every 0.1 s of each pause.
  std::vector<ArticulatorySegment> segments;
  const auto rest = [&](int64_t from, int64_t to) {
    for (double c = static_cast<double>(from) / 16000 + 0.05; c < static_cast<double>(to) / 16000;
         c += 0.1)
      segments.push_back(pause_segment(c));
  };
  int r = 1;
  for (int c = 0; c < cycles; ++c) {
    for (size_t i = 0; i < sentences.size(); ++i) {
      TimelineSentence s;
      s.text = sentences[i];
      s.sentence = static_cast<int>(i);
      s.cycle = c;
      s.first_sample = length_ + pause;
      const SpeakerStyle style = repetition_style(r++, seed);
      s.take = simulate_speech(s.text, style);  // the lips come from the whole timeline
      rest(length_, s.first_sample);
      const double start = static_cast<double>(s.first_sample) / 16000;
      for (ArticulatorySegment a :
           articulatory_segments(s.take.phonemes, {style.target_variation, style.seed})) {
        a.centre_s += start;
        segments.push_back(a);
      }
      length_ = s.first_sample + static_cast<int64_t>(s.take.audio.size());
      sentences_.push_back(std::move(s));
    }
  }
  rest(length_, length_ + pause);
  length_ += pause;  // and after the last: the timeline starts, and restarts, at rest
  const double length_s = static_cast<double>(length_) / 16000;
  // The timeline repeats: what lies near one end also shapes the other.
  const size_t n = segments.size();
  for (size_t i = 0; i < n; ++i) {
    ArticulatorySegment a = segments[i];
    if (a.centre_s < 3.0) segments.push_back({a.centre_s + length_s, a.target});
    if (a.centre_s > length_s - 3.0) segments.push_back({a.centre_s - length_s, a.target});
  }
  const auto rows = static_cast<size_t>(std::ceil(length_s * kTrajectoryRateHz)) + 1;
  std::vector<double> times(rows);
  for (size_t k = 0; k < rows; ++k) times[k] = static_cast<double>(k) / kTrajectoryRateHz;
  lips_ = coarticulate(std::move(segments), times);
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
  const double length_s = static_cast<double>(length_) / 16000;
  const double t = t_s - std::floor(t_s / length_s) * length_s;  // in [0, length)
  const double local = t * kTrajectoryRateHz;
  const auto k = std::min(static_cast<size_t>(local), lips_.rows - 1);
  const size_t k1 = std::min(k + 1, lips_.rows - 1);
  const double w = local - static_cast<double>(k);
  std::array<double, 4> v{};
  for (size_t p = 0; p < 4; ++p) v[p] = (1 - w) * lips_.at(k, p) + w * lips_.at(k1, p);
  return v;
}

int64_t SpeakerTimeline::next_lead_in(size_t index, int64_t lead, int64_t from) const {
  int64_t s0 = sentences_.at(index).first_sample - lead;
  if (s0 < from) s0 += (from - s0 + length_ - 1) / length_ * length_;
  return s0;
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
  next_sample_ = 0;
  running_ = true;
}

void SimulatedMicrophone::stop() {
  running_ = false;
}

capture::GrabStatus SimulatedMicrophone::read(capture::AudioChunk& out, int timeout_ms) {
  if (!running_) return capture::GrabStatus::kEnded;
  constexpr int64_t kPeriod = 64;  // 4 ms at 16 kHz, as the ALSA microphone reads
  const int rate = timeline_->sample_rate_hz();
  if (epoch_ns_ == 0) {  // the first simulated device to deliver starts the clock
    int64_t unset = 0;
    epoch_->compare_exchange_strong(unset, capture::monotonic_ns());
    epoch_ns_ = epoch_->load();
  }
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
