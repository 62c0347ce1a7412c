// A bounded single-producer single-consumer queue of pre-allocated elements
// (miniaudio's real-time rule: no lock, no allocation). The producer fills the
// slot returned by try_begin_push() in place and commits it; when the queue is
// full, try_begin_push() returns nullptr and the producer drops (counted by the
// caller): it never blocks. Thread safety: one producer thread, one consumer.
#pragma once

#include <atomic>
#include <cstddef>
#include <vector>

namespace speechface::capture {

template <typename T>
class SpscQueue {
 public:
  explicit SpscQueue(size_t capacity, const T& prototype = T()) : slots_(capacity + 1, prototype) {}

  // Producer: the slot to fill, or nullptr when full.
  T* try_begin_push() {
    const size_t head = head_.load(std::memory_order_relaxed);
    const size_t next = (head + 1) % slots_.size();
    if (next == tail_.load(std::memory_order_acquire)) return nullptr;
    return &slots_[head];
  }
  void commit_push() {
    head_.store((head_.load(std::memory_order_relaxed) + 1) % slots_.size(),
                std::memory_order_release);
  }
  // Consumer: the oldest element, or nullptr when empty.
  T* front() {
    const size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return nullptr;
    return &slots_[tail];
  }
  void pop() {
    tail_.store((tail_.load(std::memory_order_relaxed) + 1) % slots_.size(),
                std::memory_order_release);
  }
  size_t capacity() const { return slots_.size() - 1; }
  size_t size() const {
    const size_t h = head_.load(std::memory_order_acquire),
                 t = tail_.load(std::memory_order_acquire);
    return (h + slots_.size() - t) % slots_.size();
  }

 private:
  std::vector<T> slots_;
  alignas(64) std::atomic<size_t> head_{0};
  alignas(64) std::atomic<size_t> tail_{0};
};

}  // namespace speechface::capture
