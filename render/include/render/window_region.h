// Drawing a scene into a rectangle of the bound framebuffer: the window's back
// buffer for the panel's face view, under the user interface drawn after it.
// Antialiasing::kNone draws straight in, so on software OpenGL the face is rasterised with the
// rest of the frame: no framebuffer of its own, no copy, and no wait for it
// in the middle of the frame (the panel's frame went from 1.09 to 1.03 × an
// empty one, tests/bench/bench_panel.cpp). kMultisample4 draws into a 4×
// multisampled scene framebuffer and resolves it into the rectangle. GL thread only.
#pragma once

#include <memory>

#include "render/antialiasing.h"
#include "render/face_renderer.h"

namespace speechface::render {

class SceneFramebuffer;

class WindowRegionTarget {
 public:
  explicit WindowRegionTarget(Antialiasing antialiasing);
  ~WindowRegionTarget();
  WindowRegionTarget(const WindowRegionTarget&) = delete;
  WindowRegionTarget& operator=(const WindowRegionTarget&) = delete;

  // Prepares drawing into the rectangle (pixels from the bottom left) of the
  // framebuffer bound now, and sets `view`'s place and size to match.
  void begin(int x, int y, int width, int height, FaceView& view);
  void end();  // the multisampled scene resolved into the rectangle, which is bound again

 private:
  Antialiasing antialiasing_;
  std::unique_ptr<SceneFramebuffer> scene_;
  int x_ = 0, y_ = 0, width_ = 0, height_ = 0;
  int output_ = 0;  // the framebuffer bound at begin()
};

}  // namespace speechface::render
