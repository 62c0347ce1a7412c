// The simulated speaker as a microphone and a face: it speaks a script's
// sentences one after another (espeak-ng, simulated_speaker.h) with pauses
// between them, round and round, and says at any time what its lips do, so
// the virtual cameras' face moves in step with the sound.
//
// SpeakerTimeline is immutable once built: samples() and lips_at() are
// thread-safe. SimulatedMicrophone is a capture::Microphone over it, paced in
// real time (or as fast as read, for tests).
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "audio/simulated_speaker.h"
#include "capture/microphone.h"

namespace speechface::audio {

struct TimelineSentence {
  std::string text;
  int sentence = 0;          // its index in the script
  int cycle = 0;             // which time round the script
  int64_t first_sample = 0;  // where it starts in the timeline
  SimulatedTake take;        // its audio and phonemes (the lips are the timeline's: lips_at)
};

class SpeakerTimeline {
 public:
  // Speaks the script `cycles` times, `pause_s` of silence before each
  // sentence and after the last (so it starts at rest, and each time round the
  // face is at rest for 2·pause_s); every saying of a sentence a little different (rate, pitch,
  // articulation: repetition_style), as a speaker's repetitions are.
  SpeakerTimeline(const std::vector<std::string>& sentences, double pause_s = 0.8,
                  unsigned seed = 1, int cycles = 1);

  int sample_rate_hz() const { return 16000; }
  int64_t length_samples() const { return length_; }
  // Samples [first, first + n) of the endlessly repeated timeline.
  void samples(int64_t first, int64_t n, int16_t* out) const;
  // v1..v4 (mm, from neutral) at time t_s of the repeated timeline. One
  // coarticulation over the whole timeline, pauses included, so the lips leave
  // and reach rest as smoothly as they move within a sentence, round the
  // wrap from the last sentence to the first as well.
  std::array<double, 4> lips_at(double t_s) const;
  // The sentence being spoken at t_s, or "" in a pause.
  std::string sentence_at(double t_s) const;
  // Every saying, in timeline order: cycle by cycle, the script in order.
  const std::vector<TimelineSentence>& sentences() const { return sentences_; }
  // The first sample at or after `from` that lies `lead` samples before saying
  // `index` begins (the timeline repeats): where a take of it starts.
  int64_t next_lead_in(size_t index, int64_t lead, int64_t from) const;

 private:
  const TimelineSentence* at(int64_t sample, int64_t* offset) const;
  std::vector<TimelineSentence> sentences_;
  int64_t length_ = 0;
  Matrix lips_;  // at kTrajectoryRateHz over [0, length], row 0 at t = 0
};

class SimulatedMicrophone : public capture::Microphone {
 public:
  // `epoch` is shared with the virtual cameras: the first device to deliver
  // (its first read or grab) sets it.
  SimulatedMicrophone(std::shared_ptr<const SpeakerTimeline> timeline,
                      std::shared_ptr<std::atomic<int64_t>> epoch, bool realtime = true);

  capture::MicrophoneDescription description() const override;
  void start() override;
  capture::GrabStatus read(capture::AudioChunk& out, int timeout_ms) override;
  void stop() override;
  capture::MicrophoneCounters counters() const override;
  std::string last_error() const override { return {}; }

 private:
  std::shared_ptr<const SpeakerTimeline> timeline_;
  std::shared_ptr<std::atomic<int64_t>> epoch_;
  bool realtime_;
  int64_t epoch_ns_ = 0;
  int64_t next_sample_ = 0;
  std::atomic<uint64_t> samples_{0};
  bool running_ = false;
};

}  // namespace speechface::audio
