#include "vision/virtual_camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace speechface::vision {

VirtualCamera::VirtualCamera(std::shared_ptr<const VirtualRig> rig, int camera, StateAt state_at,
                             std::shared_ptr<std::atomic<int64_t>> epoch,
                             const capture::CameraSettings& settings)
    : rig_(std::move(rig)),
      camera_(camera),
      state_at_(std::move(state_at)),
      settings_(settings),
      epoch_(epoch ? std::move(epoch) : std::make_shared<std::atomic<int64_t>>(0)) {
  if (camera_ != 0 && camera_ != 1)
    throw std::invalid_argument("the virtual rig has cameras 0 and 1");
  if (!(settings_.fps > 0 && settings_.fps <= 240)) {
    throw std::invalid_argument("virtual camera: fps must be in (0, 240]");
  }
  const std::string e = set_exposure_gain({settings_.exposure_us, settings_.gain_db});
  if (!e.empty()) throw std::invalid_argument(e);
}

std::string VirtualCamera::set_exposure_gain(const capture::ExposureGain& want) {
  const double period_us = 1e6 / settings_.fps;
  const std::string id = description().id;
  if (want.exposure_us >= 0 &&
      !(want.exposure_us >= kMinExposureUs && want.exposure_us <= period_us)) {
    return id + ": exposure must be 10 us to one frame period (" +
           std::to_string(static_cast<int>(period_us)) + " us at " +
           std::to_string(static_cast<int>(settings_.fps)) + " fps)";
  }
  if (want.gain > kMaxGainDb) return id + ": gain must be 0 to 24 dB";
  if (want.exposure_us >= 0) exposure_us_ = want.exposure_us;
  if (want.gain >= 0) gain_db_ = want.gain;
  return "";
}

capture::ExposureGainRanges VirtualCamera::exposure_gain_ranges() const {
  return {{kMinExposureUs, 1e6 / settings_.fps}, {0, kMaxGainDb}, "dB"};
}

capture::CameraDescription VirtualCamera::description() const {
  const VirtualRigOptions& o = rig_->options();
  return {"virtual:" + std::to_string(camera_), o.width, o.height,
          o.colour ? capture::PixelFormat::kRgb8 : capture::PixelFormat::kMono8, settings_.fps};
}

void VirtualCamera::start() {
  next_ = 0;
  running_ = true;
}

void VirtualCamera::stop() {
  running_ = false;
}

capture::GrabStatus VirtualCamera::grab(capture::Frame& out, int timeout_ms) {
  if (!running_) return capture::GrabStatus::kEnded;
  const auto period_ns = static_cast<int64_t>(std::llround(1e9 / settings_.fps));
  int64_t unset = 0;  // the first simulated device to deliver starts the clock
  epoch_->compare_exchange_strong(unset, capture::monotonic_ns());
  const int64_t epoch = epoch_->load();
  if (settings_.realtime) {
    const int64_t now = capture::monotonic_ns();
    const int64_t late = now - (epoch + static_cast<int64_t>(next_) * period_ns);
    // A free-running camera: its stream buffers hold the frames nobody grabbed
    // yet; beyond those, uncollected frames are gone.
    if (late > std::max(1, settings_.buffers) * period_ns) {
      const auto skip = static_cast<uint64_t>(late / period_ns);
      next_ += skip;
      skipped_.fetch_add(skip, std::memory_order_relaxed);
    }
  }
  const int64_t due = epoch + static_cast<int64_t>(next_) * period_ns;
  if (settings_.realtime) {
    const int64_t now = capture::monotonic_ns();
    if (due - now > static_cast<int64_t>(timeout_ms) * 1'000'000) {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return capture::GrabStatus::kTimeout;
    }
    if (due > now) std::this_thread::sleep_for(std::chrono::nanoseconds(due - now));
  }
  const double t_s = static_cast<double>(next_) / settings_.fps;
  rig_->render(camera_, state_at_(t_s), next_, out.image);  // into the caller's buffer
  const double scale = exposure_us_ / kNominalExposureUs * std::pow(10.0, gain_db_ / 20.0);
  if (std::abs(scale - 1.0) > 1e-6) {
    for (uint8_t& p : out.image.pixels)
      p = static_cast<uint8_t>(std::min(255.0, std::round(p * scale)));
  }
  out.info.camera = camera_;
  out.info.sequence = next_;
  // Stamped with its exposure time, as a triggered camera's timestamp would be.
  out.info.t_ns = due;
  out.info.device_t_ns = due - epoch;
  out.info.status = capture::FrameStatus::kOk;
  ++next_;
  completed_.fetch_add(1, std::memory_order_relaxed);
  return capture::GrabStatus::kFrame;
}

capture::CameraCounters VirtualCamera::counters() const {
  capture::CameraCounters c;
  c.completed = completed_.load(std::memory_order_relaxed);
  c.underruns = skipped_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace speechface::vision
