// Rendering into a texture in the current GL context (the panel's face view):
// a 4× multisampled framebuffer resolved into an RGBA texture. GL thread only.
#pragma once

namespace speechface::render {

class TextureTarget {
 public:
  TextureTarget(int width, int height);
  ~TextureTarget();
  TextureTarget(const TextureTarget&) = delete;
  TextureTarget& operator=(const TextureTarget&) = delete;

  void begin();  // bind for drawing
  void end();    // resolve into texture() and unbind
  unsigned texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  unsigned msaa_fbo_ = 0, msaa_colour_ = 0, msaa_depth_ = 0, fbo_ = 0, texture_ = 0;
};

}  // namespace speechface::render
