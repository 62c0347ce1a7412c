#include "capture/av_ring.h"

#include <stdexcept>

namespace speechface::capture {

AvRing::AvRing(size_t capacity, const AvSlot& prototype) {
  if (capacity < 2) throw std::invalid_argument("AV ring: capacity must be at least 2");
  // Every slot's buffers are reserved at the prototype's sizes but not written:
  // a slot's pages are touched first by the writer's first frames in it, with no
  // allocation. Copying the prototype into each slot wrote every page up front:
  // 0.7 s for 2 s of two colour cameras on the 2-core VM, while the cameras
  // already streamed and their frames went unread.
  for (size_t i = 0; i < capacity; ++i) {
    slots_.push_back(std::make_unique<Entry>());
    AvSlot& s = slots_.back()->slot;
    for (int c = 0; c < 2; ++c) {
      s.frames[c].info = prototype.frames[c].info;
      s.frames[c].image.pixels.reserve(prototype.frames[c].image.pixels.size());
    }
    s.audio.reserve(prototype.audio.capacity());
  }
}

AvSlot& AvRing::begin_write() {
  Entry& e = *slots_[static_cast<size_t>(written_.load(std::memory_order_relaxed)) % slots_.size()];
  e.version.fetch_add(1, std::memory_order_relaxed);  // odd: being written
  std::atomic_thread_fence(std::memory_order_release);
  return e.slot;
}

void AvRing::end_write() {
  const int64_t k = written_.load(std::memory_order_relaxed);
  Entry& e = *slots_[static_cast<size_t>(k) % slots_.size()];
  e.slot.index = k;
  e.version.fetch_add(1, std::memory_order_release);  // even: complete
  written_.store(k + 1, std::memory_order_release);
}

bool AvRing::copy(int64_t index, AvSlot& out) const {
  const Entry& e = *slots_[static_cast<size_t>(index) % slots_.size()];
  const uint64_t before = e.version.load(std::memory_order_acquire);
  if (before & 1) return false;
  out = e.slot;
  std::atomic_thread_fence(std::memory_order_acquire);
  const uint64_t after = e.version.load(std::memory_order_relaxed);
  return before == after && out.index == index;
}

bool AvRing::read(Reader& reader, AvSlot& out) const {
  for (;;) {
    const int64_t written = written_.load(std::memory_order_acquire);
    if (reader.next >= written) return false;
    const int64_t oldest =
        written - static_cast<int64_t>(slots_.size()) + 1;  // the writer may be in written % cap
    if (reader.next < oldest) {
      reader.dropped += static_cast<uint64_t>(oldest - reader.next);
      reader.next = oldest;
    }
    if (copy(reader.next, out)) {
      ++reader.next;
      return true;
    }
    // Overtaken while copying: the slot is gone, skip it.
    ++reader.dropped;
    ++reader.next;
  }
}

bool AvRing::read_latest(AvSlot& out) const {
  for (int attempt = 0; attempt < 4; ++attempt) {
    const int64_t written = written_.load(std::memory_order_acquire);
    if (written == 0) return false;
    if (copy(written - 1, out)) return true;
  }
  return false;
}

}  // namespace speechface::capture
