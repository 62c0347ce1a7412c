// Builds the AV ring's slots (the sync thread's logic, free of threads so it
// can be tested): pairs the two cameras' frames by capture time and cuts the
// microphone's samples into 1/60 s spans on the video clock.
//
// Pairing: the oldest frames of the two cameras pair when their times are
// within half a frame period; otherwise the older one goes out alone as an
// unpaired slot (counted and logged as a gap) once the other camera has shown
// a later frame, or has shown nothing for `unpaired_after_ns`; with a camera
// ended, the other's frames go out alone. A frame that comes after its slot
// went out alone (more than `unpaired_after_ns` behind its partner) gets no
// second slot of the same time: it is dropped and logged as a late frame. Audio: slot k's span
// starts where slot k−1's ended (no sample counted twice or skipped) and ends at the sample of t_k
// + 1/60 s by the audio clock (audio_clock.h); samples of the span that never arrived are counted
// as lost, never filled in.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "capture/audio_clock.h"
#include "capture/av_ring.h"
#include "capture/microphone.h"
#include "capture/take.h"

namespace speechface::capture {

struct AssemblerOptions {
  int cameras = 2;
  double fps = 60.0;           // §3
  int sample_rate_hz = 16000;  // §3.1
  // How long a frame waits for a silent partner camera before going out
  // alone: twelve frame periods, longer than the stalls of a loaded host or the
  // fake GigE camera (about 100 ms), so a camera that only paused is waited for
  // instead of its frames arriving after their slots.
  int64_t unpaired_after_ns = 200'000'000;
  int64_t audio_wait_ns = 200'000'000;  // a slot waits this long for its audio
  bool has_microphone = true;
};

class SlotAssembler {
 public:
  explicit SlotAssembler(const AssemblerOptions& options);

  void add_audio(const AudioChunk& chunk);
  void camera_ended(int camera);
  void microphone_ended();

  enum class Step { kNothing, kConsumedFrames, kSlot, kDroppedLate };
  // Looks at the queue fronts `front[c]` (nullptr when empty). When frames go
  // into `slot`, `consumed[c]` says which fronts to pop; the slot is complete
  // (kSlot) once its audio is there, else kConsumedFrames and the caller passes
  // the same slot again. kDroppedLate: a front frame came after its slot had
  // gone out without it; `consumed` says which to pop, and its kLateFrame gap
  // is the only account of it. Gaps found (unpaired frames, lost audio, late
  // frames) go to `gaps`.
  Step step(const Frame* const front[2], bool consumed[2], AvSlot& slot, std::vector<Gap>& gaps,
            int64_t now_ns);
  double drift_ppm() const { return clock_.drift_ppm(); }
  int64_t slots_made() const { return next_index_; }

 private:
  bool take_audio(AvSlot& slot, int64_t now_ns, std::vector<Gap>& gaps);
  AssemblerOptions o_;
  AudioClock clock_;
  bool ended_[2] = {false, false};
  bool mic_ended_ = false;
  int64_t last_seen_ns_[2] = {0, 0};  // when each camera last had a frame waiting
  // Received audio: samples [buffer_first_, buffer_first_ + buffer_.size()).
  std::deque<int16_t> buffer_;
  int64_t buffer_first_ = -1;
  int64_t received_end_ = 0;                        // one past the newest sample index received
  std::vector<std::pair<int64_t, int64_t>> holes_;  // lost [from, to) in sample indices
  int64_t span_end_ = -1;                           // where the next slot's audio starts
  int64_t next_index_ = 0;
  // Time of the newest slot that went out without camera c's frame.
  int64_t without_t_ns_[2] = {0, 0};
  bool any_without_[2] = {false, false};
  // A slot assembled but waiting for its audio.
  bool pending_ = false;
};

}  // namespace speechface::capture
