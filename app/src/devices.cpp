#include "devices.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "assets.h"
#include "capture/alsa_microphone.h"
#include "capture/aravis_camera.h"
#include "capture/replay_camera.h"
#include "capture/v4l2_camera.h"
#include "vision/virtual_camera.h"

namespace speechface::app {

int64_t simulated_sample_now(const std::atomic<int64_t>& epoch,
                             const audio::SpeakerTimeline& speaker) {
  return (capture::monotonic_ns() - epoch.load()) * speaker.sample_rate_hz() / 1'000'000'000LL;
}

vision::RigState simulated_state(const audio::SpeakerTimeline& speaker, double t_s, double sway,
                                 bool chessboard) {
  vision::RigState s;
  if (chessboard) s.chessboard = vision::waved_chessboard(t_s);
  s.t_s = t_s;
  s.lips_mm = speaker.lips_at(t_s);
  if (sway != 0) {
    // It turns no further than a gentle sway: the tracker keeps each marker's
    // first template, and a head turned far changes what is around a marker.
    const double w = 2 * std::numbers::pi, deg = std::min(sway, 1.0) * std::numbers::pi / 180;
    s.head_motion.R = vision::Mat3::rotation({1.5 * deg * std::sin(w * 0.21 * t_s),
                                              2.0 * deg * std::sin(w * 0.13 * t_s + 1),
                                              1.0 * deg * std::sin(w * 0.17 * t_s + 2)});
    s.head_motion.t = vision::Vec3{3 * std::sin(w * 0.11 * t_s), 2 * std::sin(w * 0.19 * t_s + 0.5),
                                   3 * std::sin(w * 0.07 * t_s + 1)} *
                      sway;
  }
  return s;
}

Devices open_devices(const std::vector<std::string>& cameras, const std::string& microphone,
                     const capture::CameraSettings& settings, const SimulationOptions& sim) {
  Devices d;
  auto epoch = std::make_shared<std::atomic<int64_t>>(0);  // the simulated devices' shared clock
  d.sim_epoch = epoch;
  d.sim_sway = sim.sway;
  d.sim_chessboard = std::make_shared<std::atomic<bool>>(false);
  auto need_speaker = [&] {
    if (!d.speaker) {
      if (sim.sentences.empty())
        throw std::invalid_argument("the simulated speaker has no sentences");
      d.speaker =
          std::make_shared<audio::SpeakerTimeline>(sim.sentences, 0.8, sim.seed, sim.cycles);
    }
  };
  for (const std::string& spec : cameras) {
    const auto colon = spec.find(':');
    const std::string kind = spec.substr(0, colon);
    const std::string arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
    if (kind == "virtual") {
      if (arg != "0" && arg != "1")
        throw std::invalid_argument("camera '" + spec + "': use virtual:0 or virtual:1");
      need_speaker();
      if (!d.rig) {
        vision::VirtualRigOptions o;
        o.colour = sim.colour;
        d.rig = std::make_shared<vision::VirtualRig>(
            vision::MarkerSet::load(asset_path("markers/mpeg4_27.csv")), o);
      }
      auto speaker = d.speaker;
      const double sway = sim.sway;
      auto board = d.sim_chessboard;
      auto cam = std::make_unique<vision::VirtualCamera>(
          d.rig, std::stoi(arg),
          [speaker, sway, board](double t) {
            return simulated_state(*speaker, t, sway, board->load(std::memory_order_relaxed));
          },
          epoch, settings);
      d.cameras.push_back(std::move(cam));
    } else if (kind == "replay") {
      std::string dir = arg;
      int cam = static_cast<int>(d.cameras.size());
      const auto last = arg.rfind(':');
      if (last != std::string::npos && last + 1 < arg.size() &&
          arg.find_first_not_of("0123456789", last + 1) == std::string::npos) {
        dir = arg.substr(0, last);
        cam = std::stoi(arg.substr(last + 1));
      }
      d.cameras.push_back(std::make_unique<capture::ReplayCamera>(dir, cam, settings));
    } else if (kind == "aravis") {
      if (arg.empty()) {
        throw std::invalid_argument("camera '" + spec +
                                    "': name the camera, e.g. aravis:127.0.0.1");
      }
      d.cameras.push_back(capture::make_aravis_camera(arg, settings));
    } else if (kind == "v4l2") {
      if (arg.empty())
        throw std::invalid_argument("camera '" + spec +
                                    "': give the device, e.g. v4l2:/dev/video0");
      d.cameras.push_back(capture::make_v4l2_camera(arg, settings));
    } else {
      throw std::invalid_argument("camera '" + spec +
                                  "': unknown; use virtual:0|1, aravis:<id>, v4l2:/dev/videoN or "
                                  "replay:<take dir>[:<camera>]");
    }
    d.simulated_cameras.push_back(kind == "virtual");
  }
  if (microphone == "virtual") {
    need_speaker();
    d.microphone =
        std::make_unique<audio::SimulatedMicrophone>(d.speaker, epoch, settings.realtime);
  } else if (microphone.rfind("alsa:", 0) == 0) {
    capture::MicrophoneSettings m;
    m.pace = sim.pace_microphone;
    d.microphone = capture::make_alsa_microphone(microphone.substr(5), m);
  } else if (microphone != "none") {
    throw std::invalid_argument("microphone '" + microphone + "': use virtual, alsa:<pcm> or none");
  }
  return d;
}

}  // namespace speechface::app
