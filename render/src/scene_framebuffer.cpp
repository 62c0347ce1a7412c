#include "scene_framebuffer.h"

#include <epoxy/gl.h>

#include <stdexcept>
#include <string>

namespace speechface::render {

SceneFramebuffer::SceneFramebuffer(int width, int height, Antialiasing antialiasing)
    : width_(width), height_(height) {
  const int samples = antialiasing == Antialiasing::kMultisample4 ? 4 : 0;
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!complete) {
    release();
    throw std::runtime_error("the scene framebuffer is incomplete (the GL driver refused " +
                             std::to_string(width) + "×" + std::to_string(height) + ")");
  }
}

SceneFramebuffer::~SceneFramebuffer() {
  release();
}

void SceneFramebuffer::release() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &colour_);
  glDeleteRenderbuffers(1, &depth_);
  fbo_ = colour_ = depth_ = 0;
}

void SceneFramebuffer::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

void SceneFramebuffer::resolve_into(unsigned fbo, int x, int y) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);  // a multisample resolve, or a copy
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
  glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);  // the caller binds what it draws into next
}

}  // namespace speechface::render
