// A recorded take's camera played back as a Camera: at its own timing
// (realtime) or as fast as it decodes. Ends with kEnded after the last frame.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>

#include "capture/camera.h"
#include "capture/take.h"

namespace speechface::capture {

class ReplayCamera : public Camera {
 public:
  ReplayCamera(const std::filesystem::path& take_dir, int camera,
               const CameraSettings& settings = {});
  CameraDescription description() const override;
  void start() override;
  GrabStatus grab(Frame& out, int timeout_ms) override;
  void stop() override;
  CameraCounters counters() const override;
  std::string last_error() const override { return error_; }

 private:
  std::filesystem::path dir_;
  int camera_;
  CameraSettings settings_;
  std::unique_ptr<TakeReader> reader_;
  CameraDescription description_;
  int64_t first_recorded_t_ = -1;
  int64_t start_ns_ = 0;
  std::atomic<uint64_t> completed_{0};
  std::string error_;
};

}  // namespace speechface::capture
