// The live capture pipeline: one thread per camera and for the microphone,
// a sync thread that pairs frames and cuts audio into the AV ring's slots,
// and, while recording, a recorder thread that writes the ring to a take.
// The session owns and joins every thread; the devices' hot paths only fill
// pre-allocated queue slots (no lock, no allocation, no logging).
// Public methods are for one controlling thread (the UI or a command).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "capture/av_ring.h"
#include "capture/camera.h"
#include "capture/microphone.h"
#include "capture/slot_assembler.h"
#include "capture/spsc_queue.h"
#include "capture/take.h"
#include "capture/take_recorder.h"

namespace speechface::app {

struct SessionOptions {
  double ring_seconds = 2.0;  // AV ring capacity: a consumer may lag this much
  size_t camera_queue = 24;   // frames between a camera thread and the sync thread (0.4 s)
  // Per camera: whether its thread runs in the background (background_thread.h).
  // For cameras whose grab() draws the frame (the simulated rig's), not for
  // those that wait on a device, whose lateness loses frames.
  std::vector<bool> camera_in_background;
};

struct DeviceStatus {
  std::string id;
  bool running = false;
  std::string error;  // why it stopped, if it did
  double fps = 0;     // over the last second
  capture::CameraCounters camera;
  capture::ExposureGain controls;  // cameras: what is in effect
  capture::ExposureGainRanges control_ranges;
  capture::MicrophoneCounters microphone;
  uint64_t queue_dropped = 0;  // frames dropped because the sync thread lagged
};

struct SessionStatus {
  std::vector<DeviceStatus> cameras;
  DeviceStatus microphone;
  int64_t slots = 0;
  double audio_drift_ppm = 0;
  double audio_level_db = -120;  // the microphone's level (audio/level_meter.h)
  bool recording = false;
  std::string recording_dir;
  int64_t recorded_slots = 0;
  std::string recording_error;
};

class CaptureSession {
 public:
  CaptureSession(std::vector<std::unique_ptr<capture::Camera>> cameras,
                 std::unique_ptr<capture::Microphone> microphone,
                 const SessionOptions& options = {});
  ~CaptureSession();

  // Starts every device (throws naming the device that failed) and the threads.
  void start();
  void stop();
  const capture::AvRing& ring() const { return *ring_; }
  // How long the ring keeps video, in seconds at the cameras' frame rate (after start()).
  double video_kept_s() const;
  // A slot shaped like the ring's, to read into.
  capture::AvSlot slot_prototype() const { return prototype_; }
  SessionStatus status() const;
  // Exposure and gain of camera `camera` while it streams (Camera::set_exposure_gain):
  // "" when done, else why not.
  std::string set_exposure_gain(int camera, const capture::ExposureGain& want);
  std::vector<capture::CameraDescription> camera_descriptions() const;
  capture::MicrophoneDescription microphone_description() const;

  // Waits until every camera has delivered `frames` frames in pairs with the
  // others (the start-up transient is over); false on timeout.
  bool wait_until_streaming(int frames, double timeout_s);

  // Records from the next slot on into a new take directory, at most
  // `max_slots` slots when given (the take then ends by itself); returns the
  // first slot's index. Throws, saying what to do, when a device has stopped.
  int64_t start_recording(const std::filesystem::path& dir, capture::TakeInfo info,
                          int64_t max_slots = -1);
  // Stops and finishes the take with everything captured so far (or up to its
  // slot limit); returns the take's final status line: "complete";
  // "incomplete: <device>: <why>" when a device ended during it (the take is
  // kept, with where it ended, but is not one of the script's recorded takes
  // and is not tracked or trained on); "stopped: <why>" when writing failed.
  std::string stop_recording();

 private:
  void camera_loop(size_t c);
  void microphone_loop();
  void sync_loop();
  void recorder_loop(int64_t first_slot);
  std::atomic<int64_t> record_until_{INT64_MAX};  // the recorder stops before this slot
  std::vector<capture::DeviceCounter> counters() const;

  std::vector<std::unique_ptr<capture::Camera>> cameras_;
  std::unique_ptr<capture::Microphone> microphone_;
  SessionOptions options_;
  std::vector<capture::CameraDescription> descriptions_;
  capture::AvSlot prototype_;
  std::unique_ptr<capture::AvRing> ring_;
  std::vector<std::unique_ptr<capture::SpscQueue<capture::Frame>>> frame_queues_;
  std::unique_ptr<capture::SpscQueue<capture::AudioChunk>> audio_queue_;

  std::atomic<bool> running_{false};
  std::vector<std::thread> threads_;
  struct DeviceState {
    std::atomic<bool> running{false};
    std::atomic<uint64_t> queue_dropped{0};
    std::atomic<uint64_t> late_fragments{0};  // repeated pieces of frames already seen
    mutable std::mutex error_mutex;
    std::string error;
    std::string error_now() const {  // why it stopped, read from any thread
      std::lock_guard lock(error_mutex);
      return error;
    }
  };
  std::vector<std::unique_ptr<DeviceState>> camera_state_;
  DeviceState mic_state_;
  std::atomic<double> drift_ppm_{0};
  std::atomic<double> level_db_{-120};

  // Gaps found by the sync thread, handed to the recorder.
  mutable std::mutex gaps_mutex_;
  // Gaps found by the sync thread, each with the index of the slot it was
  // found in, so the recorder keeps exactly those of the take's slots.
  std::vector<std::pair<int64_t, capture::Gap>> gaps_;

  std::thread recorder_;
  std::atomic<bool> recording_{false};
  std::unique_ptr<capture::TakeRecorder> take_;  // the recorder thread's while it runs
  mutable std::mutex status_mutex_;              // guards the three strings below
  std::string recording_error_;
  std::string recording_dir_;
  std::string device_ended_;  // the first device that ended during the take, and why
  std::atomic<int64_t> recorded_slots_{0};

  // fps estimate per camera
  mutable std::mutex fps_mutex_;
  mutable std::vector<std::pair<int64_t, uint64_t>> fps_mark_;
  mutable std::vector<double> fps_;
};

}  // namespace speechface::app
