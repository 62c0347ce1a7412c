// speechface devices [--json]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "capture/alsa_microphone.h"
#include "capture/aravis_camera.h"
#include "capture/v4l2_camera.h"
#include "commands.h"

namespace speechface::app {
namespace {

void run_devices(bool json) {
  const auto gige = capture::list_aravis_cameras();
  const auto v4l2 = capture::list_v4l2_cameras();
  const auto alsa = capture::list_alsa_capture_devices();
  if (json) {
    nlohmann::json j;
    j["cameras"] = nlohmann::json::array();
    for (const auto& d : gige) {
      j["cameras"].push_back({{"spec", "aravis:" + d.address},
                              {"id", d.id},
                              {"model", d.model},
                              {"serial", d.serial},
                              {"protocol", d.protocol}});
    }
    for (const auto& d : v4l2) j["cameras"].push_back({{"spec", "v4l2:" + d.path}, {"id", d.card}});
    j["cameras"].push_back({{"spec", "virtual:0"}, {"id", "the simulated rig, left"}});
    j["cameras"].push_back({{"spec", "virtual:1"}, {"id", "the simulated rig, right"}});
    j["microphones"] = nlohmann::json::array();
    for (const auto& d : alsa)
      j["microphones"].push_back({{"spec", "alsa:" + d.name}, {"id", d.description}});
    j["microphones"].push_back({{"spec", "virtual"}, {"id", "the simulated speaker"}});
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("Cameras (use with --camera):\n");
  for (const auto& d : gige) {
    std::printf("  aravis:%-22s %s %s (%s, serial %s)\n", d.address.c_str(), d.id.c_str(),
                d.model.c_str(), d.protocol.c_str(), d.serial.c_str());
  }
  for (const auto& d : v4l2) std::printf("  v4l2:%-24s %s\n", d.path.c_str(), d.card.c_str());
  if (gige.empty() && v4l2.empty())
    std::printf("  (no GigE Vision, USB3 Vision or V4L2 camera found)\n");
  std::printf("  virtual:0, virtual:1           the simulated rig\n");
  std::printf("Microphones (use with --mic):\n");
  for (const auto& d : alsa)
    std::printf("  alsa:%-24s %s\n", d.name.c_str(), d.description.c_str());
  if (alsa.empty()) std::printf("  (no ALSA capture device found)\n");
  std::printf("  virtual                        the simulated speaker\n");
}

}  // namespace

void register_devices(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand(
      "devices",
      "List cameras (Aravis, V4L2) and ALSA capture devices.\nExample: speechface devices --json");
  c->add_flag("--json", *json, "Print JSON");
  c->callback([json] { run_devices(*json); });
}

}  // namespace speechface::app
