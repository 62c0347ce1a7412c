// One camera of the virtual rig as a capture::Camera backend, so the same
// ring, recorder and tracker run on it as on real cameras. Frame k is the rig
// at time t = k/fps after the shared epoch; `state_at` says what the face does
// then (the simulated speaker's lips, head motion). Realtime, it runs free like
// a real camera: grab() sleeps until the next frame's time. Frames due while
// nobody grabbed wait, as in a real camera's `buffers` stream buffers, and come
// as fast as they render; when more were due than those buffers hold, the
// grab skips to the newest, and the frames skipped are sequence gaps. Each frame is
// stamped with its exposure time. Exposure and gain act as on a sensor: the
// rig renders as exposed for kNominalExposureUs at 0 dB, and the picture is
// scaled by exposure / nominal · 10^(gain/20), saturating. Thread safety:
// grab() from one capture thread; counters() and the controls anywhere.
#pragma once

#include <atomic>
#include <functional>
#include <memory>

#include "capture/camera.h"
#include "vision/virtual_rig.h"

namespace speechface::vision {

class VirtualCamera : public capture::Camera {
 public:
  using StateAt = std::function<RigState(double t_s)>;
  // `epoch` is shared by the simulated devices: the first to deliver (its first
  // grab or read) sets it, so no frame is due before a capture thread asks.
  VirtualCamera(std::shared_ptr<const VirtualRig> rig, int camera, StateAt state_at,
                std::shared_ptr<std::atomic<int64_t>> epoch,
                const capture::CameraSettings& settings = {});

  capture::CameraDescription description() const override;
  void start() override;
  capture::GrabStatus grab(capture::Frame& out, int timeout_ms) override;
  void stop() override;
  capture::CameraCounters counters() const override;
  std::string last_error() const override { return {}; }
  std::string set_exposure_gain(const capture::ExposureGain& want) override;
  capture::ExposureGain exposure_gain() const override { return {exposure_us_, gain_db_}; }
  capture::ExposureGainRanges exposure_gain_ranges() const override;

  static constexpr double kNominalExposureUs = 8000;
  static constexpr double kMinExposureUs = 10, kMaxGainDb = 24;

 private:
  std::shared_ptr<const VirtualRig> rig_;
  int camera_;
  StateAt state_at_;
  capture::CameraSettings settings_;
  std::shared_ptr<std::atomic<int64_t>> epoch_;
  uint64_t next_ = 0;
  std::atomic<uint64_t> completed_{0};
  std::atomic<uint64_t> skipped_{0};
  bool running_ = false;
  std::atomic<double> exposure_us_{kNominalExposureUs}, gain_db_{0.0};
};

}  // namespace speechface::vision
