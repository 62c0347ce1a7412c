#include "panel_app.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE  // epoxy provides the GL declarations
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "assets.h"
#include "render/face_renderer.h"
#include "render/fap_deformer.h"
#include "render/lip_faps.h"
#include "render/offscreen.h"
#include "render/texture_target.h"
#include "ui/operator_panel.h"

namespace speechface::app {
namespace {

std::string glfw_error;
volatile std::sig_atomic_t g_stop = 0;  // Ctrl-C or SIGTERM: close the panel as its window would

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

// Where a frame's time goes, averaged over the last second.
struct FrameCost {
  double poll_ms = 0, face_ms = 0, ui_ms = 0, swap_ms = 0;
};

void write_state(const std::string& path, const ui::PanelSnapshot& s,
                 const ui::OperatorPanel& panel, int64_t frames, const FrameCost& cost) {
  nlohmann::json j;
  j["frames"] = frames;
  j["ui_fps"] = s.ui_fps;
  j["frame_ms"] = {
      {"poll", cost.poll_ms}, {"face", cost.face_ms}, {"ui", cost.ui_ms}, {"swap", cost.swap_ms}};
  j["simulated"] = s.simulated;
  j["views"] = nlohmann::json::array();
  j["markers"] = nlohmann::json::array();
  j["truth"] = nlohmann::json::array();
  for (int c = 0; c < 2; ++c) {
    const ui::ScreenRect r = panel.view_rect(c);
    j["views"].push_back({{"x", r.x},
                          {"y", r.y},
                          {"w", r.w},
                          {"h", r.h},
                          {"scale", panel.view_scale(c)},
                          {"image_width", s.views[c].width},
                          {"image_height", s.views[c].height}});
    nlohmann::json m = nlohmann::json::array();
    for (const auto& mk : s.views[c].markers)
      m.push_back({{"state", mk.state}, {"x", mk.x}, {"y", mk.y}, {"confidence", mk.confidence}});
    j["markers"].push_back(m);
    nlohmann::json t = nlohmann::json::array();
    for (const auto& mk : s.views[c].truth) t.push_back({{"x", mk.x}, {"y", mk.y}});
    j["truth"].push_back(t);
  }
  j["next_marker"] = s.next_marker;
  j["next_camera"] = s.next_camera;
  j["markers_ready"] = s.markers_ready;
  j["live"] = s.live;
  j["causal"] = s.causal;
  j["latency_ms"] = s.latency_ms;
  j["latency_p95_ms"] = s.latency_p95_ms;
  j["lookahead_ms"] = s.lookahead_ms;
  j["predictions"] = s.history[0].size();
  j["lips"] = s.lips;
  j["measured_valid"] = s.measured_valid;
  j["recording"] = s.recording;
  j["job"] = s.job;
  j["message"] = s.message;
  j["cameras"] = nlohmann::json::array();
  for (const auto& c : s.cameras)
    j["cameras"].push_back(
        {{"id", c.id}, {"running", c.running}, {"fps", c.fps}, {"frames", c.frames}});
  j["takes"] = nlohmann::json::array();
  for (const auto& t : s.takes)
    j["takes"].push_back(
        {{"id", t.id}, {"status", t.status}, {"frames", t.frames}, {"tracked", t.tracked}});
  const std::string tmp = path + ".tmp";
  std::ofstream(tmp) << j.dump(2) << '\n';
  std::filesystem::rename(tmp, path);
}

}  // namespace

std::filesystem::path default_session_dir() {
  const char* home = std::getenv("HOME");
  return std::filesystem::path(home && *home ? home : "/tmp") / "speechface-session";
}

bool display_available() {
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  if ((!x || !*x) && (!wl || !*wl)) return false;
  glfwSetErrorCallback([](int, const char* m) { glfw_error = m; });
  if (!glfwInit()) return false;
  glfwTerminate();
  return true;
}

int run_panel(const PanelAppOptions& o) {
  glfwSetErrorCallback([](int, const char* m) { glfw_error = m; });
  if (!glfwInit()) {
    throw std::runtime_error("cannot open a window (" + glfw_error +
                             "): the panel needs a display; under a headless machine use xvfb-run");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "speechface", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw std::runtime_error("cannot create an OpenGL 3.3 window (" + glfw_error + ")");
  }
  glfwSetWindowPos(window, 0, 0);
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  glfwSetKeyCallback(window, key_callback);  // in front of the backend's
  ImGui_ImplOpenGL3_Init("#version 330");
  int code = 0;
  {
    LiveSession session(o.live);
    const render::FaceModel face =
        render::make_default_face(0.55f);  // live: light enough for software GL
    render::FaceRenderer renderer(face, asset_path("shaders"));
    const render::FapDeformer deformer(face);
    render::TextureTarget target(400,
                                 460);  // scaled up by the panel; software GL stays near 60 fps
    ui::OperatorPanel panel;
    ui::PanelSnapshot snap;
    std::vector<ui::PanelCommand> commands;
    std::vector<glm::vec3> positions;
    render::FaceView view;
    view.width = target.width();
    view.height = target.height();
    view.distance_mm = 560;
    const float bg[3] = {0.13f, 0.14f, 0.17f};
    if (o.wait_for_model) session.wait_for_model(60);
    int64_t frames = 0;
    auto last_state = std::chrono::steady_clock::now();
    auto fps_mark = last_state;
    int fps_frames = 0;
    double ui_fps = 0;
    FrameCost cost, cost_sum;
    const auto frame_budget = std::chrono::microseconds(16667);
    g_stop = 0;
    std::signal(SIGINT, [](int) { g_stop = 1; });
    std::signal(SIGTERM, [](int) { g_stop = 1; });
    while (!glfwWindowShouldClose(window) && !g_stop) {
      const auto frame_start = std::chrono::steady_clock::now();
      glfwPollEvents();
      const auto t_poll = std::chrono::steady_clock::now();
      // The face, with the newest lips.
      int64_t audio_ns = 0;
      const auto lips = session.face_lips(&audio_ns);
      deformer.apply(render::lips_to_faps(lips, face.fapu, 0, deformer.lower_lip_per_jaw()),
                     positions);
      renderer.update(positions);
      target.begin();
      renderer.draw(view, bg);
      target.end();
      const auto t_face = std::chrono::steady_clock::now();
      session.snapshot(snap);
      snap.face_texture = target.texture();
      snap.face_width = target.width();
      snap.face_height = target.height();
      snap.face_yaw = view.yaw_deg;
      snap.face_pitch = view.pitch_deg;
      snap.face_distance = view.distance_mm;
      snap.ui_fps = ui_fps;
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      g_pressed_this_frame.clear();
      commands.clear();
      panel.draw(snap, commands);
      ImGui::Render();
      int w = 0, h = 0;
      glfwGetFramebufferSize(window, &w, &h);
      glViewport(0, 0, w, h);
      glClearColor(0.08f, 0.08f, 0.1f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      const auto t_ui = std::chrono::steady_clock::now();
      ++frames;
      const bool last = o.frames > 0 && frames >= o.frames;
      if (last && !o.screenshot.empty()) {
        render::RgbImage img;
        img.width = w;
        img.height = h;
        img.pixels.resize(static_cast<size_t>(w) * h * 3);
        std::vector<uint8_t> flipped(img.pixels.size());
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, flipped.data());
        for (int y = 0; y < h; ++y) {
          std::copy_n(
              flipped.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(h - 1 - y) * w * 3),
              static_cast<size_t>(w) * 3,
              img.pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(y) * w * 3));
        }
        render::write_png(o.screenshot, img);
      }
      glfwSwapBuffers(window);
      const auto t_swap = std::chrono::steady_clock::now();
      const auto ms = [](auto a, auto b) {
        return std::chrono::duration<double, std::milli>(b - a).count();
      };
      cost_sum.poll_ms += ms(frame_start, t_poll);
      cost_sum.face_ms += ms(t_poll, t_face);
      cost_sum.ui_ms += ms(t_face, t_ui);
      cost_sum.swap_ms += ms(t_ui, t_swap);
      session.face_shown(audio_ns, capture::monotonic_ns());
      for (const auto& [key, scancode, action, mods] : g_deferred_releases)
        ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
      g_deferred_releases.clear();
      for (const auto& c : commands) {
        if (const auto* orbit = std::get_if<ui::OrbitFace>(&c)) {
          view.yaw_deg = orbit->yaw;
          view.pitch_deg = orbit->pitch;
          view.distance_mm = orbit->distance;
        } else {
          session.handle(c);
        }
      }
      ++fps_frames;
      const auto now = std::chrono::steady_clock::now();
      if (now - fps_mark >= std::chrono::seconds(1)) {
        ui_fps = fps_frames / std::chrono::duration<double>(now - fps_mark).count();
        cost = {cost_sum.poll_ms / fps_frames, cost_sum.face_ms / fps_frames,
                cost_sum.ui_ms / fps_frames, cost_sum.swap_ms / fps_frames};
        cost_sum = {};
        fps_frames = 0;
        fps_mark = now;
      }
      if (!o.state_file.empty() && (now - last_state > std::chrono::milliseconds(100) || last)) {
        write_state(o.state_file, snap, panel, frames, cost);
        last_state = now;
      }
      if (last) break;
      // Keep to 60 frames a second when swapping does not (a virtual display).
      const auto spent = std::chrono::steady_clock::now() - frame_start;
      if (spent < frame_budget) std::this_thread::sleep_for(frame_budget - spent);
    }
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace speechface::app
