// A captured image to a PNG file (OpenCV's encoder), for exports and the
// chessboard pairs captured in the panel.
#pragma once

#include <filesystem>

#include "capture/frame.h"

namespace speechface::app {

// Throws naming the file when it cannot be written.
void write_image_png(const std::filesystem::path& path, const capture::Image& image);

}  // namespace speechface::app
