// Offscreen OpenGL 3.3 core rendering: a hidden GLFW window provides the
// context, a scene framebuffer (antialiasing.h) the image. Needs an X display (under
// CI: xvfb-run); throws saying so when there is none. One per thread.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "render/antialiasing.h"

namespace speechface::render {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // RGB, top row first
};

class OffscreenContext {
 public:
  OffscreenContext(int width, int height, Antialiasing antialiasing = Antialiasing::kMultisample4);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const;
  int height() const;
  // Makes the context current and binds the scene framebuffer for drawing.
  void begin();
  // Antialiases and reads back what was drawn since begin().
  RgbImage finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// PNG (stb_image_write). Throws when the file cannot be written.
void write_png(const std::filesystem::path& path, const RgbImage& image);

}  // namespace speechface::render
