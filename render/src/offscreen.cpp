#include "render/offscreen.h"

#define GLFW_INCLUDE_NONE  // epoxy provides the GL declarations
#include <GLFW/glfw3.h>
#include <epoxy/gl.h>
#include <stb/stb_image_write.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

#include "scene_framebuffer.h"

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
  std::unique_ptr<SceneFramebuffer> scene;
  GLuint fbo = 0, colour = 0;  // the finished image, read back
  std::vector<uint8_t> rgba;   // bottom row first (reused: no page faults per frame)
};

OffscreenContext::OffscreenContext(int width, int height, Antialiasing antialiasing)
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
  try {
    s.scene = std::make_unique<SceneFramebuffer>(width, height, antialiasing);
  } catch (...) {
    glfwDestroyWindow(s.window);
    throw;
  }
  glGenFramebuffers(1, &s.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
  glGenRenderbuffers(1, &s.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, s.colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.colour);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

OffscreenContext::~OffscreenContext() {
  Impl& s = *impl_;
  if (!s.window) return;
  glfwMakeContextCurrent(s.window);
  s.scene.reset();
  glDeleteFramebuffers(1, &s.fbo);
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
  impl_->scene->bind();
}

RgbImage OffscreenContext::finish() {
  Impl& s = *impl_;
  s.scene->resolve_into(s.fbo);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.fbo);
  RgbImage img;
  img.width = s.width;
  img.height = s.height;
  img.pixels.resize(static_cast<size_t>(s.width) * s.height * 3);
  // RGBA is the framebuffer's own layout: Mesa copies it out without a
  // conversion pass; the flip to top-row-first RGB is one pass here.
  s.rgba.resize(static_cast<size_t>(s.width) * s.height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, s.rgba.data());
  for (int y = 0; y < s.height; ++y) {
    const uint8_t* src = s.rgba.data() + static_cast<size_t>(s.height - 1 - y) * s.width * 4;
    uint8_t* dst = img.pixels.data() + static_cast<size_t>(y) * s.width * 3;
    for (int x = 0; x < s.width; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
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
