// Rendering into a texture in the current GL context (the panel's face view):
// a scene framebuffer (antialiasing.h) finished into an RGBA texture. GL thread only.
#pragma once

#include <memory>

#include "render/antialiasing.h"

namespace speechface::render {

class SceneFramebuffer;

class TextureTarget {
 public:
  TextureTarget(int width, int height, Antialiasing antialiasing);
  ~TextureTarget();
  TextureTarget(const TextureTarget&) = delete;
  TextureTarget& operator=(const TextureTarget&) = delete;

  void begin();  // bind for drawing
  void end();    // antialias into texture() and unbind
  unsigned texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  std::unique_ptr<SceneFramebuffer> scene_;
  unsigned fbo_ = 0, texture_ = 0;
};

}  // namespace speechface::render
