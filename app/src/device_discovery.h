// The cameras and microphones this machine has, as the specs `--camera` and
// `--mic` take: GigE and USB3 Vision (Aravis), V4L2, ALSA capture, and the
// simulated rig. One list for `speechface devices` and the panel's Devices tab.
// Aravis discovery asks the network: it can take a second or two.
#pragma once

#include <string>
#include <vector>

namespace speechface::app {

struct FoundDevice {
  std::string spec;         // "aravis:127.0.0.1", "v4l2:/dev/video0", "alsa:hw:1", "virtual:0"
  std::string description;  // model and serial, the card's name
};

struct FoundDevices {
  std::vector<FoundDevice> cameras, microphones;  // the simulated rig's last
};

FoundDevices discover_devices();

}  // namespace speechface::app
