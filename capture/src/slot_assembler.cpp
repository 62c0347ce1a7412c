#include "capture/slot_assembler.h"

#include <cmath>
#include <stdexcept>

namespace speechface::capture {

SlotAssembler::SlotAssembler(const AssemblerOptions& options)
    : o_(options), clock_(options.sample_rate_hz) {
  if (o_.cameras < 1 || o_.cameras > 2) throw std::invalid_argument("assembler: 1 or 2 cameras");
  if (o_.cameras == 1) ended_[1] = true;
  if (!o_.has_microphone) mic_ended_ = true;
}

void SlotAssembler::add_audio(const AudioChunk& chunk) {
  if (chunk.samples.empty()) return;
  clock_.add(chunk.first_sample, chunk.t_ns);
  if (buffer_first_ < 0) {
    buffer_first_ = chunk.first_sample;
    received_end_ = chunk.first_sample;
  }
  if (chunk.first_sample > received_end_) {
    holes_.emplace_back(received_end_, chunk.first_sample);
    // Keep the buffer contiguous: hole samples are placeholders, never handed out.
    buffer_.insert(buffer_.end(), static_cast<size_t>(chunk.first_sample - received_end_), 0);
    received_end_ = chunk.first_sample;
  }
  if (chunk.first_sample < received_end_) return;  // a repeat: ignore
  buffer_.insert(buffer_.end(), chunk.samples.begin(), chunk.samples.end());
  received_end_ += static_cast<int64_t>(chunk.samples.size());
}

void SlotAssembler::camera_ended(int camera) {
  if (camera >= 0 && camera < 2) ended_[camera] = true;
}

void SlotAssembler::microphone_ended() {
  mic_ended_ = true;
}

bool SlotAssembler::take_audio(AvSlot& slot, int64_t now_ns, std::vector<Gap>& gaps) {
  slot.audio.clear();
  slot.audio_lost = 0;
  slot.audio_span = 0;
  slot.audio_drift_ppm = clock_.drift_ppm();
  const bool waited_enough = now_ns - slot.t_ns > o_.audio_wait_ns;
  if (!clock_.ready()) {
    // No audio yet: wait a little for the microphone, then go without.
    return mic_ended_ || waited_enough;
  }
  const auto period_ns = static_cast<int64_t>(std::llround(1e9 / o_.fps));
  const int64_t start = span_end_ >= 0 ? span_end_ : std::llround(clock_.sample_at(slot.t_ns));
  const int64_t end =
      std::max(start, static_cast<int64_t>(std::llround(clock_.sample_at(slot.t_ns + period_ns))));
  if (received_end_ < end && !mic_ended_ && !waited_enough) return false;
  slot.audio_first = start;
  slot.audio_span = end - start;
  for (int64_t i = start; i < end; ++i) {
    bool in_hole = i < buffer_first_ || i >= received_end_;
    for (const auto& h : holes_) in_hole = in_hole || (i >= h.first && i < h.second);
    if (in_hole) {
      ++slot.audio_lost;
    } else {
      slot.audio.push_back(buffer_[static_cast<size_t>(i - buffer_first_)]);
    }
  }
  if (slot.audio_lost > 0) {
    gaps.push_back({GapKind::kAudioSamples, -1, slot.t_ns, slot.t_ns + period_ns, slot.audio_lost,
                    "samples of slot " + std::to_string(next_index_) + " never arrived"});
  }
  // Drop what no later slot needs.
  while (buffer_first_ >= 0 && buffer_first_ < end && !buffer_.empty()) {
    buffer_.pop_front();
    ++buffer_first_;
  }
  if (buffer_.empty() && buffer_first_ >= 0) buffer_first_ = std::max(buffer_first_, received_end_);
  std::erase_if(holes_, [&](const auto& h) { return h.second <= end; });
  span_end_ = end;
  return true;
}

SlotAssembler::Step SlotAssembler::step(const Frame* const front[2], bool consumed[2], AvSlot& slot,
                                        std::vector<Gap>& gaps, int64_t now_ns) {
  consumed[0] = consumed[1] = false;
  if (pending_) {
    if (!take_audio(slot, now_ns, gaps)) return Step::kNothing;
    pending_ = false;
    ++next_index_;
    return Step::kSlot;
  }
  const int64_t half_period = static_cast<int64_t>(5e8 / o_.fps);
  const Frame* f[2] = {front[0], o_.cameras > 1 ? front[1] : nullptr};
  for (int c = 0; c < 2; ++c) {
    if (f[c]) last_seen_ns_[c] = now_ns;
  }
  for (int c = 0; c < 2; ++c) {
    // Its time's slot has gone out (alone, its partner's): no second slot.
    if (f[c] && any_without_[c] && f[c]->info.t_ns < without_t_ns_[c] + half_period) {
      consumed[c] = true;
      gaps.push_back({GapKind::kLateFrame, c, f[c]->info.t_ns, f[c]->info.t_ns, 1,
                      "frame " + std::to_string(f[c]->info.sequence) + " of camera " +
                          std::to_string(c) + " came after its slot had gone out; not kept"});
      return Step::kDroppedLate;
    }
  }
  bool use[2] = {false, false};
  bool unpaired = false;
  if (f[0] && f[1]) {
    const int64_t dt = f[0]->info.t_ns - f[1]->info.t_ns;
    if (std::abs(dt) <= half_period) {
      use[0] = use[1] = true;
    } else {
      use[dt < 0 ? 0 : 1] = true;
      unpaired = true;
    }
  } else {
    for (int c = 0; c < 2; ++c) {
      if (!f[c]) continue;
      const int other = 1 - c;
      if (ended_[other]) {
        use[c] = true;
      } else if (now_ns - last_seen_ns_[other] > o_.unpaired_after_ns) {
        use[c] = true;
        unpaired = true;
      }
    }
  }
  if (!use[0] && !use[1]) return Step::kNothing;
  int64_t t_sum = 0;
  int n = 0;
  for (int c = 0; c < 2; ++c) {
    slot.has_frame[c] = use[c];
    if (!use[c]) continue;
    slot.frames[c] = *f[c];
    consumed[c] = true;
    t_sum += f[c]->info.t_ns;
    ++n;
  }
  slot.t_ns = t_sum / n;
  for (int c = 0; c < o_.cameras && c < 2; ++c) {
    if (use[c]) continue;
    without_t_ns_[c] = slot.t_ns;
    any_without_[c] = true;
  }
  if (unpaired) {
    const int c = use[0] ? 0 : 1;
    gaps.push_back({GapKind::kUnpaired, c, slot.t_ns, slot.t_ns, 1,
                    "frame " + std::to_string(slot.frames[c].info.sequence) + " of camera " +
                        std::to_string(c) + " had no partner within half a frame"});
  }
  if (!take_audio(slot, now_ns, gaps)) {
    pending_ = true;
    return Step::kConsumedFrames;
  }
  ++next_index_;
  return Step::kSlot;
}

}  // namespace speechface::capture
