// The presenter's view: the face alone, filling the window, for an audience,
// with one status line under it: whether the microphone hears (its level), the
// mode and the latency.
#include <imgui.h>

#include "panels.h"

namespace speechface::ui::detail {

void draw_presenting(const PanelSnapshot& s, ScreenRect& face, Controls& controls,
                     std::vector<PanelCommand>& out) {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({0, 0});
  ImGui::SetNextWindowSize(size);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoScrollWithMouse;
  if (ImGui::Begin("Presenting", nullptr, flags)) {
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    FaceOrbit orbit;
    face_area(s, {avail.x, avail.y - ImGui::GetFrameHeightWithSpacing()}, face, orbit);
    send_orbit(s, orbit, out);
    ImGui::AlignTextToFramePadding();  // the line's text level with the level bar
    // R records here too: it shows.
    if (s.recording) {
      ImGui::TextColored({1, 0.3f, 0.3f, 1}, "REC %.1f s", s.recording_s);
      ImGui::SameLine();
    }
    // The face follows only a voice the microphone hears: the presenter sees it does.
    if (s.microphone.running) {
      ImGui::TextUnformatted("mic");
      ImGui::SameLine();
      level_meter(s, 110);
      mark_control(controls, "mic level");
    } else {
      ImGui::TextColored({1, 0.3f, 0.3f, 1}, "no microphone%s%s: the face cannot follow a voice",
                         s.microphone.error.empty() ? "" : ": ", s.microphone.error.c_str());
      mark_control(controls, "no microphone");
    }
    ImGui::SameLine();
    if (s.live) {
      ImGui::Text("live lip-sync, %s: latency %.0f ms (look-ahead %.0f ms)   %s",
                  s.causal ? "causal mode" : "the paper's mode", s.latency_ms, s.lookahead_ms,
                  s.audio_out_status.c_str());
    } else {
      ImGui::TextDisabled("live lip-sync is off: the face shows the tracked lips");
    }
    const char* back = s.fullscreen ? "F or Esc: back to the panel   F11: a window again"
                                    : "F or Esc: back to the panel   F11: full screen";
    ImGui::SameLine(avail.x - ImGui::CalcTextSize(back).x);
    ImGui::TextDisabled("%s", back);
  }
  ImGui::End();
}

}  // namespace speechface::ui::detail
