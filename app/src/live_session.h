// The live application: devices and capture (CaptureSession), a vision worker
// (tracks the newest frame pair), an audio worker (streaming lip-sync on every
// slot's audio), job threads for long work (the model's: tracking takes,
// training, evaluating, on a lowered thread; the session's: recording takes,
// calibrating; the devices': switching them) and optional delayed audio
// playback. Owns and joins every thread.
// The panel thread calls snapshot() each frame and handle() for each command;
// both are thread-safe. The devices can be switched, stopped and started while
// it runs: the devices' job thread stops the two workers, replaces the capture session
// and starts them again on it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stop_token>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "audio/streaming_lip_sync.h"
#include "capture_session.h"
#include "device_discovery.h"
#include "devices.h"
#include "job_queue.h"
#include "take_start_markers.h"
#include "ui/panel_model.h"
#include "vision/live_face_tracker.h"

namespace speechface::app {

struct LiveOptions {
  std::vector<std::string> cameras{"virtual:0", "virtual:1"};
  std::string microphone = "virtual";
  double frame_rate = 60;             // §3: 60 frames per second
  std::filesystem::path session_dir;  // where takes, the corpus and models go
  std::string speaker = "speaker";
  bool place_markers_from_simulation = true;  // on the simulated rig, at start
  bool live_on_start = true;                  // start lip-sync as soon as a model is there
  bool pace_microphone = false;
  bool causal = false;                // live lip-sync without look-ahead from the start
  std::string audio_out = "default";  // the ALSA device the delayed speech plays on
  std::filesystem::path script;       // sentences to record (empty: the paper's five, Table 1)
  int repetitions = 5;                // §4: each sentence five times, in random order
  double sim_sway = 1.0;              // the simulated head's motion (SimulationOptions::sway)
};

class LiveSession {
 public:
  explicit LiveSession(const LiveOptions& options);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  void snapshot(ui::PanelSnapshot& s);
  void handle(const ui::PanelCommand& c);
  // What the face should show now (the newest prediction, or the tracked lips
  // when live lip-sync is off), and the capture time of the audio it came from.
  std::array<double, 4> face_lips(int64_t* audio_time_ns);
  // The panel drew a frame showing audio of `audio_time_ns` at `now_ns`.
  void face_shown(int64_t audio_time_ns, int64_t now_ns);
  // Waits until `deadline`, or less: until a prediction face_lips has not
  // returned yet arrives. Live, the panel waits with it before it draws the
  // face, so that the face is drawn as a prediction comes, not up to a frame later.
  void wait_for_new_lips(std::chrono::steady_clock::time_point deadline);
  // True while predictions come (live lip-sync on, and one came in the last 0.1 s).
  bool lips_coming() const;
  // Waits until a lip-sync model is loaded (the demo model is built at start on
  // the simulated rig); false on timeout, and at once on real devices.
  bool wait_for_model(double timeout_s);
  bool simulated() const;

 private:
  void vision_loop(std::shared_ptr<CaptureSession> capture);
  // The markers in this slot's pictures (the vision worker's), kept for the
  // take being recorded when it starts there (take_start_).
  void track(const capture::AvSlot& slot);
  // After the pictures were held on slot `held`: tracks the slots since, into `slot`.
  void catch_up(const CaptureSession& capture, int64_t held, capture::AvSlot& slot, int64_t& last);
  // A click on a picture older than `now`'s (the pictures shown lag the newest
  // by a frame or two, where a talking speaker's lips move up to 7 px each):
  // where the marker clicked there is in `now`'s picture, followed slot by slot
  // through the ring; empty when the ring no longer has that picture, or the
  // marker is lost on the way.
  std::optional<vision::Vec2> follow_click(const CaptureSession& capture,
                                           const ui::PlaceMarker& click,
                                           const capture::AvSlot& now) const;
  void audio_loop(std::shared_ptr<CaptureSession> capture);
  void playback_loop();
  // How far the speech played back should lag the microphone to meet the face:
  // the face's measured lag (median), or the model's look-ahead before there is
  // one. With mutex_ held.
  int64_t playback_delay_samples() const;
  // The look-ahead of the model in use, in samples. With mutex_ held.
  int64_t lookahead_samples() const;
  // The live latency (sound to face on screen) over the last frames, in ms:
  // median and 95th percentile; {0, 0} before any. With mutex_ held.
  std::pair<double, double> latency_median_p95() const;
  // The session's jobs (recording, calibrating, chessboard pairs, looking for
  // devices), in order.
  void post_job(const std::string& name, std::function<void()> job);
  // The model's jobs (tracking takes, training, evaluating, the demo model), in
  // order, below the panel's priority; a take records while they run. Each is
  // handed a token that Stop (StopModelJob) and closing ask: the job stops at
  // its next step (capture::Stopped); the log then says so, and `kept`: what
  // stays as it was.
  void post_model_job(const std::string& name, const std::string& kept,
                      std::function<void(std::stop_token)> job);
  void post_demo_model();
  // The model's jobs' progress, shown in the Model tab.
  void log(const std::string& line);
  void set_models(std::shared_ptr<const audio::Predictor> paper,
                  std::shared_ptr<const audio::Predictor> causal, const std::string& summary);
  // Jobs.
  void make_demo_model(std::stop_token stop);
  void record_take();
  void track_takes(std::stop_token stop);
  void train(std::stop_token stop);
  void evaluate(std::stop_token stop);
  void save_chessboard_pair(const std::array<capture::Image, 2>& pair, int inner_cols,
                            int inner_rows);
  void calibrate(const ui::RunCalibration& board);
  // Reads the session's takes from disk into takes_. Both job threads call
  // it; refresh_mutex_ keeps a later reading from being overwritten by an
  // earlier one.
  void refresh_takes();
  // The Model tab's takes left out, kept in the session as left_out_takes.txt.
  void load_left_out();
  void save_left_out() const;  // mutex_ held
  void scan_devices();
  // Devices (live_session_devices.cpp).
  // Opens and starts these devices with the vision and audio workers on them;
  // throws, leaving everything as it was, when a device cannot be opened.
  void open_capture(const ui::UseDevices& want);
  void close_capture();  // stops the workers and the devices
  void use_devices(const ui::UseDevices& want);
  void set_devices_running(bool on);
  // Whether a device change may start now (else the message says why); marks it started.
  bool may_change_devices(const std::string& why_not);
  std::shared_ptr<CaptureSession> capture() const;
  ui::UseDevices chosen_devices() const;  // the ones running, or to start again
  // The calibration for the devices now open: the rig's own, the session's
  // calibration.yml, or an uncalibrated placeholder. With mutex_ held.
  void choose_calibration();
  std::filesystem::path next_take_dir(int sentence, int repetition);
  // Marks the schedule entries this speaker has a complete take of in the
  // session (recorded_), when the takes or the speaker change. mutex_ held.
  void mark_recorded();
  // The first entry from `from` on (round the end) not recorded yet: `from`
  // itself when all are. mutex_ held.
  int next_unrecorded(int from) const;
  bool write_take_init(const std::filesystem::path& take);
  // Where the simulated speaker's markers are in camera `camera`'s picture of
  // device time `device_t_ns`. The simulated rig only (devices_.rig).
  std::vector<vision::Vec2> simulated_marker_pixels(int camera, int64_t device_t_ns) const;

  LiveOptions options_;  // its devices: the ones chosen last (guarded by mutex_)
  vision::MarkerSet markers_;
  std::atomic<bool> running_{true};
  std::atomic<bool> workers_running_{false};  // the vision and audio workers' own stop
  std::thread vision_thread_, audio_thread_, playback_thread_;
  // Set by the devices' job thread only while the vision and audio workers are stopped,
  // who read them without a lock; the panel's reads take mutex_.
  Devices devices_;
  std::shared_ptr<CaptureSession> capture_;           // null while the devices are stopped
  std::unique_ptr<vision::LiveFaceTracker> tracker_;  // the vision worker's

  std::mutex refresh_mutex_;  // refresh_takes()'s alone
  mutable std::mutex mutex_;  // guards everything below
  bool devices_changing_ = false;
  // vision
  vision::StereoCalibration calibration_;
  bool calibrated_ = false;  // calibration_ is the cameras' own, not the placeholder
  std::optional<vision::StereoCalibration> pending_calibration_;  // for the vision worker to take
  std::string calibration_summary_;
  std::deque<ui::PanelCommand> vision_commands_;
  std::vector<uint8_t> pictures_[2];     // newest pictures (the vision worker swaps them in)
  std::vector<uint8_t> ui_pictures_[2];  // the ones the panel reads until snapshot() swaps them
  uint64_t ui_version_[2] = {0, 0};      // the picture ui_pictures_ holds
  int img_w_[2] = {0, 0}, img_h_[2] = {0, 0}, img_channels_[2] = {1, 1};
  uint64_t img_version_[2] = {0, 0};
  int64_t img_slot_[2] = {-1, -1};  // the ring slot the pictures are from
  std::vector<vision::MarkerObservation> observations_[2];
  std::vector<vision::Vec2> truth_[2];  // the simulated rig's marker pixels in those pictures
  std::vector<vision::Vec2> guide_[2];  // where the marker asked for can be (calibrated only)
  std::optional<vision::Vec2> suggestion_[2];     // and where it is found on that curve
  std::map<int, std::set<int>> sim_cycles_used_;  // sentence → sayings recorded (simulated rig)
  TakeStartMarkers take_start_;  // the markers on the first pair of the take being recorded
  std::optional<vision::LipParameters> measured_;
  int next_marker_ = 0, next_camera_ = 0;  // the tracker's, for the panel
  bool markers_ready_ = false, neutral_captured_ = false;
  bool hold_pictures_ = false;  // asked for (H)
  bool pictures_held_ = false;  // in effect: the vision worker stays on one slot
  std::chrono::steady_clock::time_point held_since_{};
  // audio / lip-sync
  std::shared_ptr<const audio::Predictor> paper_model_, causal_model_;
  int64_t paper_lookahead_samples_ = 0, causal_lookahead_samples_ = 0;  // theirs (0: none)
  bool live_ = false, causal_ = false, reset_stream_ = true;
  std::vector<float> history_[4];
  std::array<double, 4> lips_{};
  int64_t lips_audio_ns_ = 0;
  uint64_t lips_made_ = 0, lips_read_ = 0;  // predictions made, and the newest face_lips read
  std::chrono::steady_clock::time_point lips_made_at_{};  // when the newest came
  std::condition_variable lips_arrived_;
  std::string model_summary_;
  std::deque<double> latencies_;
  std::condition_variable model_ready_;
  // devices on this machine, and the operator's last control changes
  FoundDevices found_;
  std::map<int, std::string> control_messages_;  // camera → why a change was refused
  bool scanning_ = false;
  // playback
  bool audio_out_ = false;
  std::string audio_out_status_;
  std::deque<int16_t> playback_;
  // recording
  std::string speaker_;
  std::vector<std::string> script_;
  std::vector<std::pair<int, int>> schedule_;
  int schedule_position_ = 0;
  bool scripted_recording_ = false;
  std::chrono::steady_clock::time_point recording_started_;
  std::vector<ui::TakeLine> takes_;
  std::vector<bool> recorded_;      // per schedule entry: a complete take of it (mark_recorded)
  std::set<std::string> left_out_;  // takes not to track, train on or evaluate (Model tab)
  int chessboard_pairs_ = 0;
  // jobs
  std::string job_log_, message_;
  std::string model_job_;        // the model's job running now (post_model_job), or ""
  std::stop_source model_stop_;  // its stop
  std::vector<ui::ScoreLine> scores_;
  std::vector<float> plot_true_[4], plot_pred_[4];

  // Last, so that their threads go first: the model's jobs, the session's, and
  // device changes.
  JobQueue model_jobs_, jobs_, device_jobs_;
};

}  // namespace speechface::app
