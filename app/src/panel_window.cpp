#include "panel_window.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE  // epoxy provides the GL declarations
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace speechface::app {
namespace {

std::string glfw_error;
volatile std::sig_atomic_t g_stop = 0;  // Ctrl-C or SIGTERM: close as the window's button does

// ImGui 1.86 reads key state once a frame: a key pressed and released between
// two frames (a quick tap, or xdotool) would never be seen. Such releases wait
// until the frame that saw the press has been drawn.
std::vector<int> g_pressed_this_frame;
std::vector<std::array<int, 4>> g_deferred_releases;

void key_callback(GLFWwindow* w, int key, int scancode, int action, int mods) {
  const bool seen_pressed = std::find(g_pressed_this_frame.begin(), g_pressed_this_frame.end(),
                                      key) != g_pressed_this_frame.end();
  if (action == GLFW_RELEASE && seen_pressed) {
    g_deferred_releases.push_back({key, scancode, action, mods});
    return;
  }
  if (action == GLFW_PRESS) g_pressed_this_frame.push_back(key);
  ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
}

// The panel's text and shapes read Dear ImGui's font atlas. Its glyphs are
// drawn one texel to one pixel (positions are whole pixels, the scale is 1),
// and every filled shape reads the atlas' one white texel, so nearest sampling
// gives the same picture as the backend's linear sampling, and software
// OpenGL (llvmpipe) shades those pixels with far less work: the rasteriser
// threads took 0.87–0.91 cores instead of 0.94–0.99 for the whole live panel,
// at a higher frame rate. Only the atlas' pre-drawn antialiased lines (thin
// lines read between texels) need linear sampling; without them, ImGui
// antialiases lines with their geometry, as it does any shape. After
// ImGui_ImplOpenGL3_Init, with the context current.
void sample_font_atlas_nearest() {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Flags |= ImFontAtlasFlags_NoBakedLines;
  // The atlas' texture, made now rather than at the first frame.
  ImGui_ImplOpenGL3_CreateDeviceObjects();
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<intptr_t>(io.Fonts->TexID)));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace

bool display_available() {
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  if ((!x || !*x) && (!wl || !*wl)) return false;
  glfwSetErrorCallback([](int, const char* m) { glfw_error = m; });
  if (!glfwInit()) return false;
  glfwTerminate();
  return true;
}

PanelWindow::PanelWindow(int width, int height, const char* title) {
  glfwSetErrorCallback([](int, const char* m) { glfw_error = m; });
  if (!glfwInit()) {
    throw std::runtime_error("cannot open a window (" + glfw_error +
                             "): the panel needs a display; on a headless machine use xvfb-run");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);  // the face is drawn straight into the window
  window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw std::runtime_error("cannot create an OpenGL 3.3 window (" + glfw_error +
                             "): update the graphics driver, or use Mesa's (libgl1-mesa-dri)");
  }
  glfwSetWindowPos(window_, 0, 0);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  glfwSetKeyCallback(window_, key_callback);  // in front of the backend's
  ImGui_ImplOpenGL3_Init("#version 330");
  sample_font_atlas_nearest();
  g_stop = 0;
  std::signal(SIGINT, [](int) { g_stop = 1; });
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  frame_start_ = std::chrono::steady_clock::now();
}

PanelWindow::~PanelWindow() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void PanelWindow::set_fullscreen(bool on) {
  if (on == fullscreen()) return;
  if (on) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (!mode) return;  // no monitor to fill: the window stays
    glfwGetWindowPos(window_, &windowed_[0], &windowed_[1]);
    glfwGetWindowSize(window_, &windowed_[2], &windowed_[3]);
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    glfwSetWindowMonitor(window_, nullptr, windowed_[0], windowed_[1], windowed_[2], windowed_[3],
                         GLFW_DONT_CARE);
  }
}

std::array<int, 2> PanelWindow::size() const {
  std::array<int, 2> s{};
  glfwGetWindowSize(window_, &s[0], &s[1]);
  return s;
}

bool PanelWindow::fullscreen() const {
  return glfwGetWindowMonitor(window_) != nullptr;
}

bool PanelWindow::should_close() const {
  return g_stop || glfwWindowShouldClose(window_);
}

void PanelWindow::hide() {
  glfwHideWindow(window_);
  glfwPollEvents();
}

void PanelWindow::poll() {
  glfwPollEvents();
}

void PanelWindow::new_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  g_pressed_this_frame.clear();
}

void PanelWindow::render(const std::function<void()>& beneath) {
  ImGui::Render();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  glViewport(0, 0, w, h);
  // The panel's windows draw no background (they tile the screen): this is it.
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  glClearColor(bg.x, bg.y, bg.z, 1);
  glClear(GL_COLOR_BUFFER_BIT);  // the face clears the depth of its own rectangle
  if (beneath) {
    beneath();
    glViewport(0, 0, w, h);
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());  // sets the GL state it needs
}

std::array<int, 4> PanelWindow::framebuffer_rect(const ui::ScreenRect& r) const {
  const ImGuiIO& io = ImGui::GetIO();
  const float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
  const float bottom = io.DisplaySize.y - (r.y + r.h);
  return {static_cast<int>(std::lround(r.x * sx)), static_cast<int>(std::lround(bottom * sy)),
          static_cast<int>(std::lround(r.w * sx)), static_cast<int>(std::lround(r.h * sy))};
}

render::RgbImage PanelWindow::read_back() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  render::RgbImage img;
  img.width = w;
  img.height = h;
  img.pixels.resize(static_cast<size_t>(w) * h * 3);
  std::vector<uint8_t> flipped(img.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, flipped.data());
  const size_t row = static_cast<size_t>(w) * 3;
  for (int y = 0; y < h; ++y)
    std::copy_n(flipped.data() + static_cast<size_t>(h - 1 - y) * row, row,
                img.pixels.data() + static_cast<size_t>(y) * row);
  return img;
}

void PanelWindow::flush() {
  glFlush();
}

void PanelWindow::present() {
  glfwSwapBuffers(window_);
  for (const auto& [key, scancode, action, mods] : g_deferred_releases)
    ImGui_ImplGlfw_KeyCallback(window_, key, scancode, action, mods);
  g_deferred_releases.clear();
}

void PanelWindow::pace() {
  // A sleep wakes late (by up to a millisecond on a loaded machine); the next
  // frame's sleep is that much shorter, so frames that fit in 1/60 s keep
  // 60 fps instead of losing the oversleep every frame. A swap that waits for
  // the display has spent the frame already, and nothing is slept.
  using namespace std::chrono;
  const auto until = frame_start_ + kFrame - oversleep_;
  oversleep_ = {};
  if (until > steady_clock::now()) {
    std::this_thread::sleep_until(until);
    // Woken early, it has not overslept.
    oversleep_ = std::clamp<steady_clock::duration>(
        steady_clock::now() - until, steady_clock::duration::zero(), milliseconds(2));
  }
  frame_start_ = steady_clock::now();
}

void PanelWindow::pace_to_news(
    const std::function<void(std::chrono::steady_clock::time_point)>& wait_for_news) {
  // Live, something new comes every 1/60 s (a prediction), a few ms early or
  // late. The frame goes as soon as it is there, so that drawing and showing it
  // is all that comes between the two, whatever the phase of the two clocks; a
  // late one is waited for up to kLate, and news in a flood (a worker
  // catching up) does not run frames faster than one every half frame.
  using namespace std::chrono;
  std::this_thread::sleep_until(frame_start_ + kFrame / 2);
  wait_for_news(frame_start_ + kFrame + kLate);
  oversleep_ = {};
  frame_start_ = steady_clock::now();
}

}  // namespace speechface::app
