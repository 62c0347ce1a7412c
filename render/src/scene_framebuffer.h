// Where a scene is drawn before it becomes an image: a colour and depth
// framebuffer, 4× multisampled or one sample per pixel, and the blit that
// resolves (or copies) it into the output framebuffer. GL thread only.
#pragma once

#include "render/antialiasing.h"

namespace speechface::render {

class SceneFramebuffer {
 public:
  SceneFramebuffer(int width, int height, Antialiasing antialiasing);
  ~SceneFramebuffer();
  SceneFramebuffer(const SceneFramebuffer&) = delete;
  SceneFramebuffer& operator=(const SceneFramebuffer&) = delete;

  void bind();  // for drawing the scene
  // The finished image into fbo, its bottom left corner at (x, y) there.
  void resolve_into(unsigned fbo, int x = 0, int y = 0);

 private:
  void release();

  int width_, height_;
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace speechface::render
