// Opening devices from their command-line names:
//   cameras     virtual:0, virtual:1        the simulated rig's two cameras
//               aravis:<id|address>         GigE Vision / USB3 Vision (Aravis)
//               v4l2:/dev/videoN            Video4Linux2
//               replay:<take dir>[:<cam>]   a recorded take, played back
//   microphone  virtual                     the simulated speaker (espeak-ng)
//               alsa:<pcm>                  an ALSA capture device, e.g. alsa:default
//               none                        no audio
// The virtual devices share one simulated speaker and one clock, so the
// face's lips move with the speech.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "audio/simulated_microphone.h"
#include "capture/camera.h"
#include "capture/microphone.h"
#include "vision/virtual_rig.h"

namespace speechface::app {

struct SimulationOptions {
  std::vector<std::string> sentences;  // what the simulated speaker says
  // How the head moves: 1 sways gently (±2-3 mm, turning ±1-2°), as a speaker
  // without a head-rest; 0 holds it still; more moves it that many times as far
  // about, a restless speaker (it turns no further).
  double sway = 1.0;
  bool colour = true;
  unsigned seed = 1;
  int cycles = 1;                // times round the script before it repeats exactly
  bool pace_microphone = false;  // ALSA devices faster than real time (null/file plugins)
};

struct Devices {
  std::vector<std::unique_ptr<capture::Camera>> cameras;
  std::unique_ptr<capture::Microphone> microphone;
  // Per camera: whether it is the simulated rig's, which draws each frame on
  // the CPU rather than waiting on a device (SessionOptions::camera_in_background).
  std::vector<bool> simulated_cameras;
  // Set when virtual devices are in use.
  std::shared_ptr<const audio::SpeakerTimeline> speaker;
  std::shared_ptr<const vision::VirtualRig> rig;
  std::shared_ptr<std::atomic<int64_t>> sim_epoch;  // the simulated devices' clock origin
  double sim_sway = 0;                              // SimulationOptions::sway
  // Whether the simulated operator holds a chessboard before the face (calibration).
  std::shared_ptr<std::atomic<bool>> sim_chessboard;
};

// Throws naming the device spec that cannot be opened and what is accepted.
Devices open_devices(const std::vector<std::string>& cameras, const std::string& microphone,
                     const capture::CameraSettings& settings, const SimulationOptions& sim);

// The sample the simulated speaker is saying now, on the simulated devices'
// shared clock (`epoch`, set when the first of them started).
int64_t simulated_sample_now(const std::atomic<int64_t>& epoch,
                             const audio::SpeakerTimeline& speaker);

// The simulated rig's state at time t: the speaker's lips, the head's sway
// (SimulationOptions::sway) and, when `chessboard`, the operator's board waved
// before the face.
vision::RigState simulated_state(const audio::SpeakerTimeline& speaker, double t_s, double sway,
                                 bool chessboard = false);

}  // namespace speechface::app
