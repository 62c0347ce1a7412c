// Video4Linux2 cameras (USB webcams, capture cards) through libv4l2.
//
// mmap streaming with `buffers` driver buffers; the device's GREY, YUYV or
// MJPG format ("pixel_format", default: what the device offers first among
// those) is turned into Mono8 (GREY) or Rgb8 (the others, converted by
// libv4l2's libv4lconvert). The frame rate is asked for with VIDIOC_S_PARM.
// The driver's buffer sequence numbers are the frame sequence, so drops show
// as gaps; buffers flagged V4L2_BUF_FLAG_ERROR are delivered as kIncomplete.
// Exposure is V4L2_CID_EXPOSURE_ABSOLUTE (100 us steps, automatic exposure
// switched to manual first) and gain V4L2_CID_GAIN, in the driver's own steps.
// No device is available on the development machines: only opening errors
// and discovery are tested here; streaming and the controls are not.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "capture/camera.h"

namespace speechface::capture {

struct V4l2DeviceInfo {
  std::string path;  // /dev/videoN
  std::string card;  // the driver's name for it
};

std::vector<V4l2DeviceInfo> list_v4l2_cameras();

std::unique_ptr<Camera> make_v4l2_camera(const std::string& path, const CameraSettings& settings);

}  // namespace speechface::capture
