#include "render/texture_target.h"

#include <epoxy/gl.h>

#include "scene_framebuffer.h"

namespace speechface::render {

TextureTarget::TextureTarget(int width, int height, Antialiasing antialiasing)
    : width_(width),
      height_(height),
      scene_(std::make_unique<SceneFramebuffer>(width, height, antialiasing)) {
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

TextureTarget::~TextureTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &texture_);
}

void TextureTarget::begin() {
  scene_->bind();
}

void TextureTarget::end() {
  scene_->resolve_into(fbo_);
}

}  // namespace speechface::render
