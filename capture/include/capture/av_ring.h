// The interleaved audio-video ring (§3: "a proprietary file format that
// interleaves 1/60-second of audio between video frames to ensure synchrony").
//
// Slot k holds the frame pair k and the audio samples of [t_k, t_k + 1/60 s).
// One writer (the sync thread) fills slots in place; any number of readers
// (recorder, vision, audio, preview) each keep their own cursor and read at
// their own pace. The writer never waits: a reader that falls more than the
// ring's capacity behind loses slots under the policy "skip to the oldest
// slot still held", counted in its `dropped`. Each slot is guarded by a
// sequence counter (a seqlock): a reader's copy that the writer overtook is
// detected and discarded, never used torn.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "capture/frame.h"

namespace speechface::capture {

struct AvSlot {
  int64_t index = -1;  // k
  int64_t t_ns = 0;    // the video clock: capture time of the pair
  bool has_frame[2] = {false, false};
  Frame frames[2];
  int64_t audio_first = 0;     // device sample index where the slot's span starts
  int64_t audio_span = 0;      // samples the span covers (lost ones included)
  std::vector<int16_t> audio;  // the samples received in the span, in order
  int64_t audio_lost = 0;      // samples of the span that never arrived
  double audio_drift_ppm = 0;  // the audio clock against the video clock, estimated so far
};

class AvRing {
 public:
  // `prototype` sizes every slot's buffers once (frames and audio): reserved,
  // not filled, so a slot's frames are empty until the writer assigns its own
  // (which then allocates nothing).
  AvRing(size_t capacity, const AvSlot& prototype);

  size_t capacity() const { return slots_.size(); }
  // Writer: the slot to fill for index written(); then publish it.
  AvSlot& begin_write();
  void end_write();
  // Slots published so far.
  int64_t written() const { return written_.load(std::memory_order_acquire); }

  struct Reader {
    int64_t next = 0;      // index of the next slot to read
    uint64_t dropped = 0;  // slots lost to "skip to the oldest"
  };
  // Copies slot reader.next into `out` and advances; false when it is not
  // written yet. A reader that was lapped skips ahead and counts the loss.
  bool read(Reader& reader, AvSlot& out) const;
  // The newest slot, for previews that only want the latest picture.
  bool read_latest(AvSlot& out) const;

 private:
  struct Entry {
    std::atomic<uint64_t> version{0};  // odd while the writer is in it
    AvSlot slot;
  };
  bool copy(int64_t index, AvSlot& out) const;
  std::vector<std::unique_ptr<Entry>> slots_;
  std::atomic<int64_t> written_{0};
};

}  // namespace speechface::capture
