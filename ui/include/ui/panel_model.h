// What the operator panel shows and what it can ask for. The panel reads one
// PanelSnapshot per frame (made by the application from its workers) and
// returns PanelCommands; it never computes anything itself.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace speechface::ui {

struct DeviceLine {
  std::string id;
  bool running = false;
  std::string error;
  double fps = 0;
  uint64_t frames = 0, incomplete = 0, dropped = 0, resent = 0, missing_packets = 0;
  double exposure_us = -1, gain = -1;                // cameras; < 0: no such control
  double exposure_min_us = 0, exposure_max_us = -1;  // what the camera takes (max < min: nothing)
  double gain_min = 0, gain_max = -1;
  std::string gain_unit;        // "dB", or "steps" (V4L2: the driver's own)
  std::string control_message;  // why the last change was refused
};

struct FoundDeviceLine {
  std::string spec;  // what --camera / --mic take
  std::string description;
};

struct MarkerView {
  float x = 0, y = 0;  // image pixels
  float confidence = 0;
  int state = 0;  // 0 unplaced, 1 tracking, 2 lost, 3 not visible in this view
};

struct ImagePoint {
  float x = 0, y = 0;  // image pixels
};

struct CameraImage {
  int width = 0, height = 0;
  // Rows of width × channels bytes: grey (1 channel) or RGBA (4); valid
  // during the frame; nullptr when there is no picture.
  const uint8_t* pixels = nullptr;
  int channels = 1;
  uint64_t version = 0;  // changes when the picture does
  int64_t slot = -1;     // the AV ring slot it is from
  std::vector<MarkerView> markers;
  std::vector<MarkerView> truth;  // the simulated rig's true marker centres (else empty)
  // Calibrated, and the marker asked for in this view placed in the other:
  // where it can be here (its epipolar curve there), near to far; else empty.
  std::vector<ImagePoint> guide;
  // There, the marker found on that curve, for Enter to place.
  std::optional<ImagePoint> suggestion;
};

struct TakeLine {
  std::string id, speaker, sentence, status, dir;
  int repetition = 0;
  int64_t frames[2] = {0, 0};
  int64_t missing = 0;
  int64_t audio_gaps = 0;
  bool tracked = false;
  bool chosen = true;  // for tracking, training and evaluating (Model tab)
};

struct ScoreLine {  // one row of Table 2, for the paper's mode and the causal one
  std::string name;
  double eps = 0, rho = 0;
  double causal_eps = 0, causal_rho = 0;
};

struct PanelSnapshot {
  bool simulated = false;
  // Devices
  std::vector<DeviceLine> cameras;
  DeviceLine microphone;
  double audio_level_db = -120;
  double drift_ppm = 0;
  std::vector<FoundDeviceLine> found_cameras, found_microphones;  // on this machine
  bool scanning_devices = false;
  // The devices chosen (running, or stopped by the operator), as --camera / --mic specs.
  std::vector<std::string> camera_specs;
  std::string microphone_spec;
  double frame_rate = 60;
  bool devices_running = false;
  bool devices_changing = false;  // a switch, stop or start is under way
  // Cameras and markers
  CameraImage views[2];
  std::vector<std::string> marker_names;  // "8.3 left lip corner"
  std::vector<bool> marker_needed;        // in both views: cannot be marked not visible
  int next_marker = 0;                    // the one the panel asks for
  int next_camera = 0;
  bool markers_ready = false;  // every marker placed (or not visible) in both views
  // The pictures held still for clicking (H): asked for, and in effect (on a
  // slot with a picture from every camera), for so long; clicks go on them, and
  // on release the tracker follows the face through the video it missed.
  bool hold_pictures = false;
  bool pictures_held = false;
  double held_s = 0;
  double video_kept_s = 2;  // the AV ring's length: a longer hold makes the tracker jump
  std::array<double, 4> measured_lips{};  // v1..v4 from the markers, minus neutral
  bool measured_valid = false;
  // Recording
  std::string speaker;
  std::vector<std::string> script;
  std::vector<std::pair<int, int>> schedule;  // (sentence, repetition) in the order to record
  int schedule_position = 0;
  std::string prompt;
  bool prompt_recorded = false;  // this speaker has a complete take of the prompt already
  int schedule_recorded = 0;     // schedule entries with a complete take
  bool recording = false;
  double recording_s = 0;
  std::string recording_error;
  bool neutral_captured = false;
  std::vector<TakeLine> takes;
  // Calibration
  int chessboard_pairs = 0;
  std::string calibration_summary;
  bool chessboard_held = false;        // the simulated operator holds up the rig's board
  int board_cols = 9, board_rows = 6;  // the board this rig is calibrated with
  double board_square_mm = 25;
  // The session's job running now (recording a take, calibrating...), or "".
  std::string job;
  // Model
  std::string model_job;            // the model's job running now (training...), or ""
  bool model_job_stopping = false;  // Stop was pressed: it stops at its next step
  std::string job_log;              // the model's jobs' progress
  std::vector<ScoreLine> scores;    // Table 2; the last row is the mean
  std::vector<float> plot_true[4], plot_pred[4];
  std::string model_summary;
  // Live lip-sync
  bool live = false;
  bool causal = false;
  std::vector<float> history[4];  // predicted v1..v4, newest last
  std::array<double, 4> lips{};   // what the face shows now
  double latency_ms = 0, latency_p95_ms = 0;
  double lookahead_ms = 0;
  bool audio_out = false;
  std::string audio_out_status;
  // Face
  // The application draws the face into the rectangle the panel leaves for it
  // (OperatorPanel::face_rect), under the panel.
  float face_aspect = 1.15f;  // that rectangle's height / width
  float face_yaw = 0, face_pitch = 0, face_distance = 560;
  // Status line
  std::string message;
  double ui_fps = 0;
  bool fullscreen = false;  // the window fills the screen
};

// Commands the panel sends back.
struct PlaceMarker {
  int camera;
  int marker;
  float x, y;          // image pixels of the click
  bool exact = false;  // as clicked (Shift held); else moved to the marker's centre nearby
  // The picture clicked on (CameraImage::slot): the marker is placed there and
  // followed to the newest picture, where it may have moved since. -1: the newest.
  int64_t slot = -1;
};
// The operator says this camera cannot see the marker: not asked for or
// tracked there (refused, with the reason, for one the lips need in both).
struct MarkNotVisible {
  int camera;
  int marker;
};
struct AskAgainNotVisible {};  // those marked not visible are asked for again
struct HoldPictures {
  bool on;
};
struct PlaceAllFromSimulation {};
struct ClearMarkers {};
struct CaptureNeutral {};
struct StartRecording {};
struct StopRecording {};
struct SetSpeaker {
  std::string name;
};
struct SkipPrompt {
  int delta;
};
struct CaptureChessboardPair {  // kept only when both views show the whole board
  int inner_cols = 9, inner_rows = 6;
};
struct RunCalibration {
  int inner_cols = 9, inner_rows = 6;  // the board's inner corners
  double square_mm = 25;               // sets the units: the lips come out in mm
};
struct UseSimulatedCalibration {};
struct HoldUpChessboard {  // simulated rig: the operator holds the board before the face
  bool on;
};
// The Model tab's choice of takes: those left out are not tracked, trained on
// or evaluated.
struct ChooseTakes {
  std::vector<std::string> ids;
  bool chosen = true;
};
struct TrackTakes {};
struct TrainModel {};
struct EvaluateModel {};
struct UseDemoModel {};
struct StopModelJob {};  // the running one stops at its next step
struct SetLive {
  bool on;
};
struct SetCausal {
  bool on;
};
struct SetAudioOut {
  bool on;
};
// F11: the window fills the screen, or is a window again (the application's).
struct SetFullscreen {
  bool on = true;
};
struct OrbitFace {
  float yaw, pitch, distance;
};
struct RescanDevices {};
struct SetExposureGain {
  int camera;
  double exposure_us, gain;  // < 0: leave it; gain in the camera's unit
};
// Stops the devices in use and starts these (specs as --camera and --mic take);
// when they cannot be opened, the ones in use go on.
struct UseDevices {
  std::vector<std::string> cameras;
  std::string microphone;
  double frame_rate = 60;
};
struct SetDevicesRunning {
  bool on;
};

using PanelCommand =
    std::variant<PlaceMarker, MarkNotVisible, AskAgainNotVisible, HoldPictures,
                 PlaceAllFromSimulation, ClearMarkers, CaptureNeutral, StartRecording,
                 StopRecording, SetSpeaker, SkipPrompt, CaptureChessboardPair, RunCalibration,
                 UseSimulatedCalibration, HoldUpChessboard, TrackTakes, TrainModel, EvaluateModel,
                 UseDemoModel, StopModelJob, SetLive, SetCausal, SetAudioOut, OrbitFace,
                 RescanDevices, SetExposureGain, UseDevices, SetDevicesRunning, ChooseTakes,
                 SetFullscreen>;

}  // namespace speechface::ui
