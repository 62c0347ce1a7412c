#include "render/offscreen.h"

#define GLFW_INCLUDE_NONE  // epoxy provides the GL declarations
#include <GLFW/glfw3.h>
#include <epoxy/gl.h>
#include <stb/stb_image_write.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

namespace speechface::render {
namespace {

std::string glfw_error;
void on_glfw_error(int, const char* message) {
  glfw_error = message;
}

// GLFW must be initialised once per process (its calls belong to the main
// thread; offscreen rendering uses it from whichever thread renders).
void ensure_glfw() {
  static std::once_flag once;
  static bool ok = false;
  std::call_once(once, [] {
    glfwSetErrorCallback(on_glfw_error);
    ok = glfwInit() == GLFW_TRUE;
  });
  if (!ok) {
    throw std::runtime_error("cannot start GLFW (" + glfw_error +
                             "); rendering needs an X display: run under xvfb-run, or set DISPLAY");
  }
}

}  // namespace

struct OffscreenContext::Impl {
  GLFWwindow* window = nullptr;
  int width = 0, height = 0;
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0, fbo = 0, colour = 0;
};

OffscreenContext::OffscreenContext(int width, int height, int samples)
    : impl_(std::make_unique<Impl>()) {
  ensure_glfw();
  Impl& s = *impl_;
  s.width = width;
  s.height = height;
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  s.window = glfwCreateWindow(64, 64, "speechface offscreen", nullptr, nullptr);
  if (!s.window) {
    throw std::runtime_error("cannot create an OpenGL 3.3 core context (" + glfw_error + ")");
  }
  glfwMakeContextCurrent(s.window);
  glGenFramebuffers(1, &s.msaa_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, s.msaa_fbo);
  glGenRenderbuffers(1, &s.msaa_colour);
  glBindRenderbuffer(GL_RENDERBUFFER, s.msaa_colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_RGBA8, width,
                                   height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.msaa_colour);
  glGenRenderbuffers(1, &s.msaa_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, s.msaa_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_DEPTH_COMPONENT24,
                                   width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s.msaa_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("offscreen framebuffer is incomplete");
  }
  glGenFramebuffers(1, &s.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
  glGenRenderbuffers(1, &s.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, s.colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.colour);
}

OffscreenContext::~OffscreenContext() {
  Impl& s = *impl_;
  if (!s.window) return;
  glfwMakeContextCurrent(s.window);
  glDeleteFramebuffers(1, &s.msaa_fbo);
  glDeleteFramebuffers(1, &s.fbo);
  glDeleteRenderbuffers(1, &s.msaa_colour);
  glDeleteRenderbuffers(1, &s.msaa_depth);
  glDeleteRenderbuffers(1, &s.colour);
  glfwDestroyWindow(s.window);
}

int OffscreenContext::width() const {
  return impl_->width;
}
int OffscreenContext::height() const {
  return impl_->height;
}

void OffscreenContext::begin() {
  glfwMakeContextCurrent(impl_->window);
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->msaa_fbo);
}

RgbImage OffscreenContext::finish() {
  Impl& s = *impl_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.fbo);
  glBlitFramebuffer(0, 0, s.width, s.height, 0, 0, s.width, s.height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.fbo);
  RgbImage img;
  img.width = s.width;
  img.height = s.height;
  img.pixels.resize(static_cast<size_t>(s.width) * s.height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<uint8_t> flipped(img.pixels.size());
  glReadPixels(0, 0, s.width, s.height, GL_RGB, GL_UNSIGNED_BYTE, flipped.data());
  const size_t row = static_cast<size_t>(s.width) * 3;
  for (int y = 0; y < s.height; ++y) {
    std::copy(
        flipped.begin() + static_cast<std::ptrdiff_t>(row * static_cast<size_t>(s.height - 1 - y)),
        flipped.begin() + static_cast<std::ptrdiff_t>(row * static_cast<size_t>(s.height - y)),
        img.pixels.begin() + static_cast<std::ptrdiff_t>(row * static_cast<size_t>(y)));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return img;
}

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  if (!stbi_write_png(path.c_str(), image.width, image.height, 3, image.pixels.data(),
                      image.width * 3)) {
    throw std::runtime_error(path.string() + ": cannot write the PNG; is the disk full?");
  }
}

}  // namespace speechface::render
