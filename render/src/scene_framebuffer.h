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

  void bind();                      // for drawing the scene
  void resolve_into(unsigned fbo);  // the finished image into fbo (same size)

 private:
  void release();

  int width_, height_;
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace speechface::render
