// LiveSession's devices: opening them with the vision and audio workers on
// them, switching to others, stopping and starting them again (the Devices
// tab). Switches run on the device queue; the workers are stopped while the
// capture session is replaced, so they read devices_ and tracker_ unlocked.
#include <chrono>
#include <cstdio>
#include <thread>

#include "live_session.h"

namespace speechface::app {
namespace {

std::string describe(const ui::UseDevices& d) {
  std::string s;
  for (const auto& c : d.cameras) s += c + " + ";
  char fps[32];
  std::snprintf(fps, sizeof fps, " at %g fps", d.frame_rate);
  return s + d.microphone + fps;
}

}  // namespace

std::shared_ptr<CaptureSession> LiveSession::capture() const {
  std::lock_guard lock(mutex_);
  return capture_;
}

ui::UseDevices LiveSession::chosen_devices() const {
  std::lock_guard lock(mutex_);
  return {options_.cameras, options_.microphone, options_.frame_rate};
}

void LiveSession::choose_calibration() {
  const auto file = options_.session_dir / "calibration.yml";
  if (devices_.rig) {
    calibration_ = devices_.rig->calibration();
    calibrated_ = true;
    calibration_summary_ = "the simulated rig's own cameras (exact)";
    return;
  }
  calibrated_ = false;
  calibration_ = vision::VirtualRig(markers_).calibration();
  calibration_summary_ = "not calibrated: 3D and v1..v4 are only indicative until you calibrate";
  if (!std::filesystem::exists(file)) return;
  try {
    calibration_ = vision::StereoCalibration::load(file);
    calibrated_ = true;
    calibration_summary_ = "loaded " + file.string();
  } catch (const std::exception& e) {
    calibration_summary_ = std::string(e.what()) + "; " + calibration_summary_;
  }
}

void LiveSession::open_capture(const ui::UseDevices& want) {
  SimulationOptions sim;
  sim.sentences = script_;
  sim.cycles = 5;  // each repetition of a sentence said differently, as a person would
  sim.pace_microphone = options_.pace_microphone;
  sim.sway = options_.sim_sway;
  capture::CameraSettings settings;
  settings.fps = want.frame_rate;
  Devices devices = open_devices(want.cameras, want.microphone, settings, sim);
  SessionOptions capture_options;
  capture_options.camera_in_background = devices.simulated_cameras;
  auto session = std::make_shared<CaptureSession>(std::move(devices.cameras),
                                                  std::move(devices.microphone), capture_options);
  session->start();  // throws naming the device that failed
  {
    std::lock_guard lock(mutex_);
    devices_ = std::move(devices);
    capture_ = session;
    options_.cameras = want.cameras;
    options_.microphone = want.microphone;
    options_.frame_rate = want.frame_rate;
    // Markers are placed again on the new pictures, with their calibration.
    next_marker_ = next_camera_ = 0;
    markers_ready_ = neutral_captured_ = false;
    vision_commands_.clear();
    control_messages_.clear();
    choose_calibration();
    pending_calibration_.reset();
    tracker_ = std::make_unique<vision::LiveFaceTracker>(markers_, calibration_);
    reset_stream_ = true;
    latencies_.clear();
  }
  workers_running_ = true;
  vision_thread_ = std::thread([this, session] { vision_loop(session); });
  audio_thread_ = std::thread([this, session] { audio_loop(session); });
  if (devices_.rig && options_.place_markers_from_simulation) handle(ui::PlaceAllFromSimulation{});
}

void LiveSession::close_capture() {
  workers_running_ = false;
  for (auto* t : {&vision_thread_, &audio_thread_}) {
    if (t->joinable()) t->join();
  }
  std::shared_ptr<CaptureSession> old;
  {
    std::lock_guard lock(mutex_);
    old = std::move(capture_);  // capture_ is null from here
    devices_.sim_chessboard.reset();
    // Nothing of these devices stays on show: pictures, markers, lips.
    for (int c = 0; c < 2; ++c) {
      pictures_[c].clear();
      img_w_[c] = img_h_[c] = 0;
      ++img_version_[c];
      img_slot_[c] = -1;
      observations_[c].clear();
      truth_[c].clear();
      guide_[c].clear();
      suggestion_[c].reset();
    }
    measured_.reset();
  }
  if (!old) return;
  // The panel thread may hold it for a moment, reading its status.
  while (old.use_count() > 1) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  try {
    if (old->status().recording) old->stop_recording();
  } catch (...) {
  }
  old->stop();
}

void LiveSession::use_devices(const ui::UseDevices& want) {
  const ui::UseDevices before = chosen_devices();
  const bool was_running = capture() != nullptr;
  close_capture();
  std::string message;
  try {
    open_capture(want);
    message = "now on " + describe(want);
  } catch (const std::exception& e) {
    message = std::string("could not switch: ") + e.what();
    if (was_running) {
      try {
        open_capture(before);
        message += "; still on " + describe(before);
      } catch (const std::exception& again) {
        message += "; the devices before did not start again either: " + std::string(again.what());
      }
    }
  }
  bool want_demo_model = false;
  {
    std::lock_guard lock(mutex_);
    message_ = message;
    devices_changing_ = false;
    want_demo_model = devices_.rig && !paper_model_;
  }
  if (want_demo_model) post_demo_model();
}

void LiveSession::set_devices_running(bool on) {
  std::string message;
  if (!on) {
    close_capture();
    message = "devices stopped: Start in the Devices tab starts them again";
  } else if (!capture()) {
    const ui::UseDevices chosen = chosen_devices();
    try {
      open_capture(chosen);
      message = "started " + describe(chosen);
    } catch (const std::exception& e) {
      message = std::string("could not start the devices: ") + e.what();
    }
  }
  std::lock_guard lock(mutex_);
  if (!message.empty()) message_ = message;
  devices_changing_ = false;
}

}  // namespace speechface::app
