#include "ui/operator_panel.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>

#include "panels.h"

namespace speechface::ui {

struct OperatorPanel::Impl {
  detail::CameraViewState views[2];
  detail::CalibrationForm calibration;
  detail::DeviceForm devices;
  ScreenRect face;
  detail::Controls controls;
  float cameras_content_h = 0;  // how tall the camera window's content was last frame
  bool presenting = false;      // the face alone, for an audience
};

OperatorPanel::OperatorPanel() : impl_(std::make_unique<Impl>()) {}

OperatorPanel::~OperatorPanel() {
  for (auto& v : impl_->views) {
    for (auto& t : v.textures)
      if (t.id) glDeleteTextures(1, &t.id);
  }
}

ViewPlacement OperatorPanel::view(int c) const {
  const detail::CameraViewState& v = impl_->views[c];
  return {v.rect, v.scale, v.x0, v.y0, v.labels};
}
ScreenRect OperatorPanel::face_rect() const {
  return impl_->face;
}
bool OperatorPanel::presenting() const {
  return impl_->presenting;
}
void OperatorPanel::set_presenting(bool on) {
  impl_->presenting = on;
}
const std::map<std::string, ScreenRect>& OperatorPanel::controls() const {
  return impl_->controls;
}

namespace detail {
void mark_control(Controls& controls, const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  controls[name] = {a.x, a.y, b.x - a.x, b.y - a.y};
}
}  // namespace detail

void OperatorPanel::draw(const PanelSnapshot& s, std::vector<PanelCommand>& out) {
  // R starts and stops a take (when no text field has the keyboard). ImGui 1.86
  // indexes keys by the backend's codes: GLFW's for letters are their ASCII.
  if (!ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed('R', false)) {
    if (s.recording) {
      out.push_back(StopRecording{});
    } else {
      out.push_back(StartRecording{});  // waits for a session job running (calibrating), once
    }
  }
  // H holds the camera pictures still for clicking, and lets them go.
  // F shows the face alone and brings the panel back; so does Esc. F11
  // fills the screen (ImGui 1.86 has no name for it: GLFW's code is 300).
  if (!ImGui::GetIO().WantTextInput) {
    if (ImGui::IsKeyPressed('H', false)) out.push_back(HoldPictures{!s.hold_pictures});
    if (ImGui::IsKeyPressed('F', false)) impl_->presenting = !impl_->presenting;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) impl_->presenting = false;
  }
  constexpr int kKeyF11 = 300;
  if (ImGui::IsKeyPressed(kKeyF11, false)) out.push_back(SetFullscreen{!s.fullscreen});
  impl_->controls.clear();
  impl_->face = {};
  if (impl_->presenting) {
    detail::draw_presenting(s, impl_->face, impl_->controls, out);
    return;
  }
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const float left_w = 430, right_w = std::max(340.0f, size.x * 0.27f);
  const float mid_w = size.x - left_w - right_w;
  // The four windows tile the screen, so they draw no background of their own:
  // the window's clear is it (PanelWindow::render). A blended full-screen pass
  // is most of a frame's fill on software OpenGL.
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBackground;

  ImGui::SetNextWindowPos({0, 0});
  ImGui::SetNextWindowSize({left_w, size.y});
  if (ImGui::Begin("Session", nullptr, fixed)) {
    ImGui::TextColored({0.6f, 0.8f, 1.0f, 1.0f}, "speechface%s",
                       s.simulated ? "  (simulated rig)" : "");
    // The status line has room for three lines whatever it says, so that the
    // tabs and their buttons stay where they are as it changes.
    const float top = ImGui::GetCursorPosY();
    ImGui::TextWrapped("%s", s.message.c_str());
    const float room = 3 * ImGui::GetTextLineHeightWithSpacing();
    if (const float used = ImGui::GetCursorPosY() - top; used < room)
      ImGui::Dummy({0, room - used - ImGui::GetStyle().ItemSpacing.y});
    ImGui::Separator();
    if (ImGui::BeginTabBar("tabs")) {
      // Each tab's button is marked, whether its page is the one open or not.
      const auto tab = [&](const char* name) {
        const bool open = ImGui::BeginTabItem(name);
        detail::mark_control(impl_->controls, std::string("tab:") + name);
        return open;
      };
      if (tab("Devices")) {
        detail::draw_devices(s, impl_->devices, impl_->controls, out);
        ImGui::EndTabItem();
      }
      if (tab("Recording")) {
        detail::draw_recording(s, out);
        ImGui::EndTabItem();
      }
      if (tab("Calibration")) {
        detail::draw_calibration(s, impl_->calibration, out);
        ImGui::EndTabItem();
      }
      if (tab("Model")) {
        detail::draw_model(s, impl_->controls, out);
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
  }
  ImGui::End();

  // The camera window is as tall as its views were last frame (their size
  // follows the width); the live plots below get the rest of the height.
  const float cameras_h = impl_->cameras_content_h > 0
                              ? std::clamp(impl_->cameras_content_h, size.y * 0.3f, size.y * 0.62f)
                              : size.y * 0.62f;
  ImGui::SetNextWindowPos({left_w, 0});
  ImGui::SetNextWindowSize({mid_w, cameras_h});
  // The wheel zooms the views; their window fits them and never scrolls (a
  // scroll bar would narrow the views, and so make them fit again).
  if (ImGui::Begin("Cameras", nullptr,
                   fixed | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoScrollbar)) {
    detail::draw_cameras(s, impl_->views, impl_->controls, out);
    impl_->cameras_content_h = ImGui::GetCursorPosY() + ImGui::GetStyle().WindowPadding.y;
  }
  ImGui::End();

  ImGui::SetNextWindowPos({left_w, cameras_h});
  ImGui::SetNextWindowSize({mid_w, size.y - cameras_h});
  if (ImGui::Begin("Live lip-sync", nullptr, fixed)) detail::draw_live(s, out);
  ImGui::End();

  ImGui::SetNextWindowPos({left_w + mid_w, 0});
  ImGui::SetNextWindowSize({right_w, size.y});
  if (ImGui::Begin("Face", nullptr, fixed))
    detail::draw_face(s, impl_->face, impl_->controls, out, impl_->presenting);
  ImGui::End();
}

}  // namespace speechface::ui
