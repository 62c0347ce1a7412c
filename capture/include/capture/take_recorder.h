// Writes AV-ring slots into a take: the recorder's logic, free of threads.
// Every frame gets its index row, every received sample goes to audio.wav,
// every slot to slots.csv; slots the recorder lost in the ring are logged as
// gaps per camera. Flushes about once a second. Not thread-safe: the recorder
// thread's.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "capture/av_ring.h"
#include "capture/take.h"

namespace speechface::capture {

class TakeRecorder {
 public:
  TakeRecorder(const std::filesystem::path& dir, const TakeInfo& info);

  // One slot; `lost_before` slots were lost in the ring since the last call.
  // Throws on a write error (the take is then stopped: call finish()).
  void write(const AvSlot& slot, uint64_t lost_before);
  void write_gaps(const std::vector<Gap>& gaps);
  void finish(const std::string& status, const std::vector<DeviceCounter>& counters);

  int64_t slots_written() const { return slots_; }
  const std::filesystem::path& dir() const { return writer_->dir(); }

 private:
  std::unique_ptr<TakeWriter> writer_;
  size_t cameras_;
  int64_t slots_ = 0;
  int64_t last_flush_t_ns_ = 0;
  int64_t last_t_ns_ = 0;
};

}  // namespace speechface::capture
