#include "device_discovery.h"

#include "capture/alsa_microphone.h"
#include "capture/aravis_camera.h"
#include "capture/v4l2_camera.h"

namespace speechface::app {

FoundDevices discover_devices() {
  FoundDevices f;
  for (const auto& d : capture::list_aravis_cameras()) {
    f.cameras.push_back({"aravis:" + d.address,
                         d.id + " " + d.model + " (" + d.protocol + ", serial " + d.serial + ")"});
  }
  for (const auto& d : capture::list_v4l2_cameras())
    f.cameras.push_back({"v4l2:" + d.path, d.card});
  f.cameras.push_back({"virtual:0", "the simulated rig, left"});
  f.cameras.push_back({"virtual:1", "the simulated rig, right"});
  for (const auto& d : capture::list_alsa_capture_devices())
    f.microphones.push_back({"alsa:" + d.name, d.description});
  f.microphones.push_back({"virtual", "the simulated speaker"});
  return f;
}

}  // namespace speechface::app
