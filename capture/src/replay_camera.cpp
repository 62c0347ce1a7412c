#include "capture/replay_camera.h"

#include <chrono>
#include <stdexcept>
#include <thread>

namespace speechface::capture {

ReplayCamera::ReplayCamera(const std::filesystem::path& take_dir, int camera,
                           const CameraSettings& settings)
    : dir_(take_dir), camera_(camera), settings_(settings) {}

CameraDescription ReplayCamera::description() const {
  return description_;
}

void ReplayCamera::start() {
  reader_ = std::make_unique<TakeReader>(dir_);
  if (camera_ < 0 || static_cast<size_t>(camera_) >= reader_->info().cameras.size()) {
    throw std::runtime_error(dir_.string() + ": the take has no camera " + std::to_string(camera_));
  }
  description_ = reader_->info().cameras[static_cast<size_t>(camera_)];
  description_.id = "replay:" + dir_.string() + ":" + std::to_string(camera_);
  first_recorded_t_ = -1;
  start_ns_ = monotonic_ns();
}

void ReplayCamera::stop() {
  reader_.reset();
}

GrabStatus ReplayCamera::grab(Frame& out, int timeout_ms) {
  if (!reader_) return GrabStatus::kEnded;
  FrameRecord rec;
  try {
    if (!reader_->next_frame(camera_, rec, out.image)) return GrabStatus::kEnded;
  } catch (const std::exception& e) {
    error_ = e.what();
    return GrabStatus::kError;
  }
  if (first_recorded_t_ < 0) {
    // The clock starts at the first frame delivered, not at start(): opening and decoding
    // the first frame takes time that must not eat into the recorded spacing.
    first_recorded_t_ = rec.t_ns;
    start_ns_ = monotonic_ns();
  }
  const int64_t offset = rec.t_ns - first_recorded_t_;
  if (settings_.realtime) {
    const int64_t due = start_ns_ + offset;
    const int64_t wait = due - monotonic_ns();
    (void)timeout_ms;  // a frame is always delivered; pacing only delays it
    if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
  }
  out.info.camera = camera_;
  out.info.sequence = rec.sequence;
  out.info.t_ns = settings_.realtime ? monotonic_ns() : start_ns_ + offset;
  out.info.device_t_ns = rec.t_ns;
  out.info.status = FrameStatus::kOk;
  completed_.fetch_add(1, std::memory_order_relaxed);
  return GrabStatus::kFrame;
}

CameraCounters ReplayCamera::counters() const {
  CameraCounters c;
  c.completed = completed_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace speechface::capture
