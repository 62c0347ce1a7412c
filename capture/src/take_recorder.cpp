#include "capture/take_recorder.h"

namespace speechface::capture {

TakeRecorder::TakeRecorder(const std::filesystem::path& dir, const TakeInfo& info)
    : writer_(std::make_unique<TakeWriter>(dir, info)), cameras_(info.cameras.size()) {}

void TakeRecorder::write(const AvSlot& slot, uint64_t lost_before) {
  if (lost_before > 0) {
    for (size_t c = 0; c < cameras_; ++c) {
      writer_->write_gap({GapKind::kRingOverrun, static_cast<int>(c), last_t_ns_, slot.t_ns,
                          static_cast<int64_t>(lost_before),
                          "the recorder fell behind and lost these slots in the AV ring"});
    }
  }
  for (size_t c = 0; c < cameras_ && c < 2; ++c) {
    if (slot.has_frame[c]) writer_->write_frame(slot.frames[c]);
  }
  if (!slot.audio.empty()) writer_->write_audio(slot.audio_first, slot.t_ns, slot.audio);
  SlotRecord r;
  r.slot = slot.index;
  r.t_ns = slot.t_ns;
  for (int c = 0; c < 2; ++c) {
    r.sequence[c] = slot.has_frame[c] ? static_cast<int64_t>(slot.frames[c].info.sequence) : -1;
  }
  r.audio_first = slot.audio_first;
  r.audio_count = slot.audio_span;
  writer_->write_slot(r);
  ++slots_;
  last_t_ns_ = slot.t_ns;
  if (slot.t_ns - last_flush_t_ns_ >= 1'000'000'000LL) {
    writer_->flush();
    last_flush_t_ns_ = slot.t_ns;
  }
}

void TakeRecorder::write_gaps(const std::vector<Gap>& gaps) {
  for (const Gap& g : gaps) writer_->write_gap(g);
}

void TakeRecorder::finish(const std::string& status, const std::vector<DeviceCounter>& counters) {
  writer_->finish(status, counters);
}

}  // namespace speechface::capture
