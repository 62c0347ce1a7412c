#include "render/window_region.h"

#include <epoxy/gl.h>

#include "scene_framebuffer.h"

namespace speechface::render {

WindowRegionTarget::WindowRegionTarget(Antialiasing antialiasing) : antialiasing_(antialiasing) {}

WindowRegionTarget::~WindowRegionTarget() = default;

void WindowRegionTarget::begin(int x, int y, int width, int height, FaceView& view) {
  x_ = x;
  y_ = y;
  view.width = width;
  view.height = height;
  if (antialiasing_ == Antialiasing::kNone) {
    view.x = x;
    view.y = y;
    return;
  }
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &output_);
  if (!scene_ || width != width_ || height != height_)
    scene_ = std::make_unique<SceneFramebuffer>(width, height, antialiasing_);
  width_ = width;
  height_ = height;
  scene_->bind();
  view.x = view.y = 0;
}

void WindowRegionTarget::end() {
  if (antialiasing_ == Antialiasing::kNone) return;
  scene_->resolve_into(static_cast<unsigned>(output_), x_, y_);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<unsigned>(output_));
}

}  // namespace speechface::render
