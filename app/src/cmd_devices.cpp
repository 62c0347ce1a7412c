// speechface devices [--json]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "device_discovery.h"

namespace speechface::app {
namespace {

void run_devices(bool json) {
  const FoundDevices found = discover_devices();
  if (json) {
    const auto as_json = [](const std::vector<FoundDevice>& devices) {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& d : devices) a.push_back({{"spec", d.spec}, {"id", d.description}});
      return a;
    };
    const nlohmann::json j = {{"cameras", as_json(found.cameras)},
                              {"microphones", as_json(found.microphones)}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("Cameras (use with --camera):\n");
  if (found.cameras.size() == 2)
    std::printf("  (no GigE Vision, USB3 Vision or V4L2 camera found)\n");
  for (const auto& d : found.cameras)
    std::printf("  %-30s %s\n", d.spec.c_str(), d.description.c_str());
  std::printf("Microphones (use with --mic):\n");
  if (found.microphones.size() == 1) std::printf("  (no ALSA capture device found)\n");
  for (const auto& d : found.microphones)
    std::printf("  %-30s %s\n", d.spec.c_str(), d.description.c_str());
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
