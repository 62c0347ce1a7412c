// GigE Vision and USB3 Vision cameras through Aravis 0.8.
//
// Opened by device id, serial, or address ("127.0.0.1"). Pixel formats Mono8,
// RGB8 and Bayer*8 (demosaiced to RGB with libswscale on the capture thread);
// region, exposure, gain, frame rate, trigger (free-running or a named trigger
// source); packet resend on or off; `buffers` pre-allocated stream buffers
// cycle between Aravis's input and output queues. Every buffer's status is
// checked: a frame with missing packets is delivered as kIncomplete, never as
// good. The 16-bit GigE Vision block ids are unwrapped into a 64-bit sequence.
// Counters mirror Aravis's stream statistics (completed, failures, underruns,
// missing and resent packets).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "capture/camera.h"

namespace speechface::capture {

struct AravisDeviceInfo {
  std::string id, model, serial, address, protocol;
};

// Every Aravis camera reachable now (GigE Vision, USB3 Vision; and Aravis's
// in-process Fake interface when `include_fake`).
std::vector<AravisDeviceInfo> list_aravis_cameras(bool include_fake = false);

// `name` as accepted by Aravis (id, serial or address). Throws nothing until start().
std::unique_ptr<Camera> make_aravis_camera(const std::string& name, const CameraSettings& settings);

}  // namespace speechface::capture
