// LiveSession: what the panel sees (snapshot) and what it asks for (handle).
#include <algorithm>
#include <cstdio>
#include <tuple>

#include "live_session.h"
#include "overloaded.h"

namespace speechface::app {
namespace {

ui::DeviceLine line_of(const DeviceStatus& d, bool camera) {
  ui::DeviceLine l;
  l.id = d.id;
  l.running = d.running;
  l.error = d.error;
  l.fps = d.fps;
  if (camera) {
    l.frames = d.camera.completed;
    l.incomplete = d.camera.incomplete;
    l.dropped = d.queue_dropped + d.camera.underruns;
    l.resent = d.camera.resent_packets;
    l.missing_packets = d.camera.missing_packets;
    l.exposure_us = d.controls.exposure_us;
    l.gain = d.controls.gain;
    l.exposure_min_us = d.control_ranges.exposure_us.min;
    l.exposure_max_us = d.control_ranges.exposure_us.max;
    l.gain_min = d.control_ranges.gain.min;
    l.gain_max = d.control_ranges.gain.max;
    l.gain_unit = d.control_ranges.gain_unit;
  } else {
    l.frames = d.microphone.samples;
    l.dropped = d.microphone.xruns;
  }
  return l;
}

}  // namespace

void LiveSession::snapshot(ui::PanelSnapshot& s) {
  SessionStatus st;
  bool running = false;
  if (const auto c = capture()) {  // let go at once: a device switch waits for it
    st = c->status();
    running = true;
  }
  std::lock_guard lock(mutex_);
  s.simulated = static_cast<bool>(devices_.rig);
  s.camera_specs = options_.cameras;
  s.microphone_spec = options_.microphone;
  s.frame_rate = options_.frame_rate;
  s.devices_running = running;
  s.devices_changing = devices_changing_;
  s.cameras.clear();
  for (const auto& c : st.cameras) {
    s.cameras.push_back(line_of(c, true));
    const auto m = control_messages_.find(static_cast<int>(s.cameras.size()) - 1);
    if (m != control_messages_.end()) s.cameras.back().control_message = m->second;
  }
  s.microphone = line_of(st.microphone, false);
  s.audio_level_db = st.audio_level_db;
  s.drift_ppm = st.audio_drift_ppm;
  s.found_cameras.clear();
  for (const auto& d : found_.cameras) s.found_cameras.push_back({d.spec, d.description});
  s.found_microphones.clear();
  for (const auto& d : found_.microphones) s.found_microphones.push_back({d.spec, d.description});
  s.scanning_devices = scanning_;
  if (s.marker_names.empty()) {  // the same every frame
    for (const auto& m : markers_.markers()) s.marker_names.push_back(m.fdp + " " + m.prompt);
    s.marker_needed = vision::needed_in_both_views(markers_);
  }
  for (int c = 0; c < 2; ++c) {
    ui::CameraImage& v = s.views[c];
    if (ui_version_[c] != img_version_[c]) {  // a new picture: the two buffers change places
      std::swap(ui_pictures_[c], pictures_[c]);
      ui_version_[c] = img_version_[c];
    }
    v.width = img_w_[c];
    v.height = img_h_[c];
    v.pixels = ui_pictures_[c].empty() ? nullptr : ui_pictures_[c].data();
    v.channels = img_channels_[c];
    v.version = img_version_[c];
    v.slot = img_slot_[c];
    v.markers.clear();
    for (const auto& o : observations_[c]) {
      v.markers.push_back({static_cast<float>(o.px.x), static_cast<float>(o.px.y),
                           static_cast<float>(o.confidence),
                           o.state == vision::MarkerState::kTracking     ? 1
                           : o.state == vision::MarkerState::kLost       ? 2
                           : o.state == vision::MarkerState::kNotVisible ? 3
                                                                         : 0});
    }
    v.guide.clear();
    for (const auto& p : guide_[c])
      v.guide.push_back({static_cast<float>(p.x), static_cast<float>(p.y)});
    v.suggestion.reset();
    if (suggestion_[c])
      v.suggestion = ui::ImagePoint{static_cast<float>(suggestion_[c]->x),
                                    static_cast<float>(suggestion_[c]->y)};
    v.truth.clear();
    for (const auto& t : truth_[c])
      v.truth.push_back({static_cast<float>(t.x), static_cast<float>(t.y), 1, 1});
  }
  s.hold_pictures = hold_pictures_;
  s.pictures_held = pictures_held_;
  s.held_s =
      pictures_held_
          ? std::chrono::duration<double>(std::chrono::steady_clock::now() - held_since_).count()
          : 0;
  s.video_kept_s = capture_ ? capture_->video_kept_s() : SessionOptions{}.ring_seconds;
  s.markers_ready = markers_ready_;
  s.next_marker = next_marker_;
  s.next_camera = next_camera_;
  s.measured_valid = measured_.has_value();
  if (measured_) s.measured_lips = *measured_;
  s.speaker = speaker_;
  s.script = script_;
  s.schedule = schedule_;
  s.schedule_position = schedule_position_;
  const auto& [sentence, rep] = schedule_[static_cast<size_t>(
      std::min<int>(schedule_position_, static_cast<int>(schedule_.size()) - 1))];
  s.prompt = script_[static_cast<size_t>(sentence)];
  s.prompt_recorded = recorded_[static_cast<size_t>(schedule_position_)];
  s.schedule_recorded = static_cast<int>(std::count(recorded_.begin(), recorded_.end(), true));
  s.recording = st.recording;
  s.recording_s =
      st.recording
          ? std::chrono::duration<double>(std::chrono::steady_clock::now() - recording_started_)
                .count()
          : 0;
  s.recording_error = st.recording_error;
  s.neutral_captured = neutral_captured_;
  s.takes = takes_;
  for (auto& t : s.takes) t.chosen = !left_out_.count(t.id);
  s.chessboard_pairs = chessboard_pairs_;
  s.calibration_summary = calibration_summary_;
  s.chessboard_held = devices_.sim_chessboard && devices_.sim_chessboard->load();
  if (devices_.rig) {  // the simulated operator's board
    const vision::HeldChessboard board;
    s.board_cols = board.inner_cols;
    s.board_rows = board.inner_rows;
    s.board_square_mm = board.square_mm;
  }
  s.job = jobs_.running();
  s.model_job = model_job_;
  s.model_job_stopping = !s.model_job.empty() && model_stop_.stop_requested();
  s.job_log = job_log_;
  s.scores = scores_;
  for (int p = 0; p < 4; ++p) {
    s.plot_true[p] = plot_true_[p];
    s.plot_pred[p] = plot_pred_[p];
    s.history[p] = history_[p];
  }
  s.model_summary = model_summary_.empty()
                        ? "no model yet: record, track and train, or use the demo model"
                        : model_summary_;
  s.live = live_;
  s.causal = causal_;
  s.lips = live_ && paper_model_ ? lips_ : (measured_ ? *measured_ : std::array<double, 4>{});
  if (!latencies_.empty()) std::tie(s.latency_ms, s.latency_p95_ms) = latency_median_p95();
  s.lookahead_ms = 1000.0 * static_cast<double>(lookahead_samples()) / 16000.0;
  s.audio_out = audio_out_;
  s.audio_out_status = audio_out_status_;
  s.message = message_;
}

bool LiveSession::may_change_devices(const std::string& why_not) {
  std::lock_guard lock(mutex_);
  if (!why_not.empty()) {
    message_ = why_not;
    return false;
  }
  if (devices_changing_) {
    message_ = "the devices are changing already: wait a moment";
    return false;
  }
  if (scripted_recording_) {
    message_ = "a take is being recorded: stop it before changing the devices";
    return false;
  }
  devices_changing_ = true;
  return true;
}

void LiveSession::handle(const ui::PanelCommand& command) {
  const auto to_vision_worker = [&](const ui::PanelCommand& c) {  // it carries them out in order
    std::lock_guard lock(mutex_);
    vision_commands_.push_back(c);
  };
  std::visit(
      Overloaded{
          [&](const ui::PlaceMarker& c) { to_vision_worker(c); },
          [&](const ui::MarkNotVisible& c) { to_vision_worker(c); },
          [&](const ui::AskAgainNotVisible& c) { to_vision_worker(c); },
          [&](const ui::HoldPictures& c) {
            std::lock_guard lock(mutex_);
            hold_pictures_ = c.on;
          },
          [&](const ui::PlaceAllFromSimulation& c) { to_vision_worker(c); },
          [&](const ui::ClearMarkers& c) { to_vision_worker(c); },
          [&](const ui::CaptureNeutral& c) {
            std::lock_guard lock(mutex_);
            if (hold_pictures_) {
              message_ = "the neutral face is measured on live pictures: let them go (H) first";
              return;
            }
            vision_commands_.push_back(c);
            message_ = "capturing the neutral face: keep still for half a second";
          },
          [&](const ui::StartRecording&) {
            {
              std::lock_guard lock(mutex_);
              if (scripted_recording_) return;  // one take at a time
              if (devices_changing_ || !capture_) {
                message_ = devices_changing_ ? "the devices are changing: record in a moment"
                                             : "the devices are stopped: Start them first";
                return;
              }
              scripted_recording_ = true;  // no device change until the take is over
            }
            post_job("recording a take", [this] {
              try {
                record_take();
              } catch (...) {
                std::lock_guard lock(mutex_);
                scripted_recording_ = false;
                throw;
              }
            });
          },
          [&](const ui::StopRecording&) {
            std::lock_guard lock(mutex_);
            scripted_recording_ = false;  // the recording job sees this and stops
          },
          [&](const ui::SetSpeaker& c) {
            std::lock_guard lock(mutex_);
            speaker_ = c.name.empty() ? "speaker" : c.name;
            mark_recorded();
            schedule_position_ = next_unrecorded(0);  // this speaker's first take to record
          },
          [&](const ui::SkipPrompt& c) {
            std::lock_guard lock(mutex_);
            schedule_position_ =
                std::clamp(schedule_position_ + c.delta, 0, static_cast<int>(schedule_.size()) - 1);
          },
          [&](const ui::CaptureChessboardPair& c) {  // the vision worker takes the pair
            std::lock_guard lock(mutex_);
            if (!capture_) {
              message_ = "a chessboard pair needs a picture from both cameras";
              return;
            }
            vision_commands_.push_back(c);
          },
          [&](const ui::RunCalibration& c) {
            post_job("calibrating", [this, c] { calibrate(c); });
          },
          [&](const ui::HoldUpChessboard& c) {
            std::lock_guard lock(mutex_);
            if (devices_.sim_chessboard) devices_.sim_chessboard->store(c.on);
          },
          [&](const ui::UseSimulatedCalibration&) {
            std::lock_guard lock(mutex_);
            if (!devices_.rig) return;
            calibration_ = devices_.rig->calibration();
            calibrated_ = true;
            pending_calibration_ = calibration_;
            calibration_summary_ = "the simulated rig's own cameras (exact)";
          },
          [&](const ui::TrackTakes&) {
            post_model_job("tracking takes",
                           "the takes tracked before stay tracked; Track takes does the rest",
                           [this](std::stop_token stop) { track_takes(stop); });
          },
          [&](const ui::TrainModel&) {
            post_model_job("training", "the live lip-sync keeps the model it had",
                           [this](std::stop_token stop) { train(stop); });
          },
          [&](const ui::StopModelJob&) {
            std::lock_guard lock(mutex_);
            model_stop_.request_stop();
          },
          [&](const ui::ChooseTakes& c) {
            std::lock_guard lock(mutex_);
            for (const auto& id : c.ids) {
              if (c.chosen) {
                left_out_.erase(id);
              } else {
                left_out_.insert(id);
              }
            }
            try {
              save_left_out();
            } catch (const std::exception& e) {
              message_ = e.what();
            }
          },
          [&](const ui::EvaluateModel&) {
            post_model_job("evaluating", "the table stays the last evaluation's",
                           [this](std::stop_token stop) { evaluate(stop); });
          },
          [&](const ui::UseDemoModel&) { post_demo_model(); },
          [&](const ui::SetLive& c) {
            std::lock_guard lock(mutex_);
            live_ = c.on;
            reset_stream_ = true;
          },
          [&](const ui::SetCausal& c) {
            std::lock_guard lock(mutex_);
            causal_ = c.on;
            reset_stream_ = true;
            latencies_.clear();
          },
          [&](const ui::SetAudioOut& c) {
            std::lock_guard lock(mutex_);
            audio_out_ = c.on;
            if (!c.on) {
              audio_out_status_.clear();
              playback_.clear();  // what was not played yet is not played later
            }
          },
          [&](const ui::OrbitFace&) {},  // the window's: run_panel takes them
          [&](const ui::SetFullscreen&) {},
          [&](const ui::SetExposureGain& c) {
            const auto session = capture();
            const std::string why =
                session ? session->set_exposure_gain(c.camera, {c.exposure_us, c.gain})
                        : "the devices are stopped";
            std::lock_guard lock(mutex_);
            control_messages_[c.camera] = why;
          },
          [&](const ui::UseDevices& c) {
            ui::UseDevices want = c;
            std::erase(want.cameras, std::string());
            std::string why_not;
            if (want.cameras.empty()) why_not = "choose at least one camera";
            if (!(want.frame_rate >= 1 && want.frame_rate <= 240))
              why_not = "the frame rate must be 1 to 240 fps";
            if (!may_change_devices(why_not)) return;
            device_jobs_.post("switching devices", [this, want] { use_devices(want); });
          },
          [&](const ui::SetDevicesRunning& c) {
            if (!may_change_devices("")) return;
            device_jobs_.post(c.on ? "starting the devices" : "stopping the devices",
                              [this, on = c.on] { set_devices_running(on); });
          },
          [&](const ui::RescanDevices&) {
            {
              std::lock_guard lock(mutex_);
              if (scanning_) return;
              scanning_ = true;
            }
            post_job("looking for devices", [this] { scan_devices(); });
          },
      },
      command);
}

}  // namespace speechface::app
