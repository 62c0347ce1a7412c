// The two camera views: live pictures, markers with labels and confidence,
// placement by click (the panel asks for each marker in turn, in both views),
// drag to correct, a lost marker placed again with one click; N (or the button)
// says the view cannot see the marker asked for, or the lost one under the
// mouse, and Ask again undoes that. On calibrated cameras a thin yellow curve
// shows where the marker asked for can be in the second view, a circle the
// marker found on it, and Enter places that one. The wheel zooms
// a view about the mouse and the right button drags it; the other view follows. A loupe shows the
// picture around the mouse at full resolution and more while placing; a click
// goes to the marker's centre nearby unless Shift is held.
#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "panels.h"

namespace speechface::ui::detail {
namespace {

void upload(CameraViewState& v, const CameraImage& img) {
  if (!img.pixels || img.version == v.uploaded_version) return;
  CameraViewState::Texture& t = v.textures[v.texture && v.texture == v.textures[0].id ? 1 : 0];
  if (!t.id) {
    glGenTextures(1, &t.id);
    glBindTexture(GL_TEXTURE_2D, t.id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  }
  glBindTexture(GL_TEXTURE_2D, t.id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const bool grey = img.channels == 1;
  const GLenum format = grey ? GL_RED : GL_RGBA;
  if (t.w != img.width || t.h != img.height || t.channels != img.channels) {
    glTexImage2D(GL_TEXTURE_2D, 0, grey ? GL_R8 : GL_RGBA8, img.width, img.height, 0, format,
                 GL_UNSIGNED_BYTE, img.pixels);
    // A grey picture (a quarter of the bytes to upload) shows its one channel as grey.
    const GLint swizzle[4] = {GL_RED, grey ? GL_RED : GL_GREEN, grey ? GL_RED : GL_BLUE,
                              grey ? GL_ONE : GL_ALPHA};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    t.w = img.width;
    t.h = img.height;
    t.channels = img.channels;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, img.width, img.height, format, GL_UNSIGNED_BYTE,
                    img.pixels);
  }
  v.texture = t.id;
  v.uploaded_version = img.version;
}

bool needed(const PanelSnapshot& s, int marker) {
  return static_cast<size_t>(marker) >= s.marker_needed.size() ||
         s.marker_needed[static_cast<size_t>(marker)];
}

// N, when no text field has the keyboard (GLFW's code for a letter is its ASCII).
bool key_n_pressed() {
  return !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed('N', false);
}

bool key_enter_pressed() {
  return !ImGui::GetIO().WantTextInput &&
         (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) ||
          ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), false));
}

ImU32 marker_colour(bool lost) {
  return lost ? IM_COL32(255, 60, 60, 255) : IM_COL32(80, 255, 120, 220);
}

// The picture around (mx, my) in image pixels, magnified, with a cross hair
// where a click would go. It opens on the side away from the other view (the
// left view's to the left of the mouse, the right one's to the right), so that
// it never covers the other view's picture, where the operator looks next.
void loupe(CameraViewState& v, int camera, const CameraImage& img, float mx, float my,
           const char* text) {
  constexpr float kHalf = 20;   // image pixels either side
  constexpr float kSize = 200;  // on screen
  const float w = static_cast<float>(img.width), h = static_cast<float>(img.height);
  const ImVec2 mouse = ImGui::GetIO().MousePos, screen = ImGui::GetIO().DisplaySize;
  const float x = camera == 0 ? std::max(0.0f, mouse.x - 16 - v.loupe_w)
                              : std::min(mouse.x + 16, screen.x - v.loupe_w);
  ImGui::SetNextWindowPos({x, mouse.y + 8});
  ImGui::BeginTooltip();
  v.loupe_w = ImGui::GetWindowWidth();
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(v.texture)), {kSize, kSize},
               {(mx - kHalf) / w, (my - kHalf) / h}, {(mx + kHalf) / w, (my + kHalf) / h});
  const ImVec2 lo = ImGui::GetItemRectMin();
  const ImVec2 c{lo.x + kSize / 2, lo.y + kSize / 2};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddLine({c.x - 12, c.y}, {c.x - 3, c.y}, IM_COL32(255, 220, 80, 255), 1.5f);
  dl->AddLine({c.x + 3, c.y}, {c.x + 12, c.y}, IM_COL32(255, 220, 80, 255), 1.5f);
  dl->AddLine({c.x, c.y - 12}, {c.x, c.y - 3}, IM_COL32(255, 220, 80, 255), 1.5f);
  dl->AddLine({c.x, c.y + 3}, {c.x, c.y + 12}, IM_COL32(255, 220, 80, 255), 1.5f);
  if (*text) ImGui::TextUnformatted(text);
  ImGui::TextDisabled("x %.1f  y %.1f   Shift: place exactly here", mx, my);
  ImGui::EndTooltip();
}

// Wheel zooms about the mouse, the right button drags the picture; the view
// never shows beyond the picture's edges.
void zoom_and_pan(CameraViewState& v, const CameraImage& img, float fit, const ImVec2& origin,
                  bool hovered) {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mouse = io.MousePos;
  if (hovered && io.MouseWheel != 0) {
    const float mx = v.x0 + (mouse.x - origin.x) / v.scale;
    const float my = v.y0 + (mouse.y - origin.y) / v.scale;
    v.zoom = std::clamp(v.zoom * std::pow(1.25f, io.MouseWheel), 1.0f, 8.0f);
    v.scale = fit * v.zoom;
    v.x0 = mx - (mouse.x - origin.x) / v.scale;  // the pixel under the mouse stays there
    v.y0 = my - (mouse.y - origin.y) / v.scale;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) v.panning = true;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Right)) v.panning = false;
  if (v.panning) {
    v.x0 -= io.MouseDelta.x / v.scale;
    v.y0 -= io.MouseDelta.y / v.scale;
  }
  const float w = static_cast<float>(img.width), h = static_cast<float>(img.height);
  v.x0 = std::clamp(v.x0, 0.0f, w - w / v.zoom);
  v.y0 = std::clamp(v.y0, 0.0f, h - h / v.zoom);
}

void view(int c, const PanelSnapshot& s, CameraViewState views[2], float width,
          std::vector<PanelCommand>& out) {
  CameraViewState& v = views[c];
  const CameraImage& img = s.views[c];
  upload(v, img);
  ImGui::BeginGroup();
  ImGui::Text("camera %d%s", c, c == 0 ? " (left)" : " (right)");
  if (s.pictures_held) {
    ImGui::SameLine();
    ImGui::TextColored({1, 0.85f, 0.3f, 1}, "HELD");
  }
  if (v.zoom > 1) {
    ImGui::SameLine();
    ImGui::TextDisabled("%.1fx", v.zoom);
  }
  if (!v.texture || img.width == 0) {
    ImGui::Dummy({width, width * 0.75f});
    ImGui::EndGroup();
    return;
  }
  const float fit = width / static_cast<float>(img.width);
  const ImVec2 size{width, static_cast<float>(img.height) * fit};
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  v.rect = {origin.x, origin.y, size.x, size.y};
  v.scale = fit * v.zoom;
  // Zoomed before the picture is drawn, so the picture and its markers agree.
  const ImVec2 far{origin.x + size.x, origin.y + size.y};
  const float zoom = v.zoom, x0 = v.x0, y0 = v.y0;
  zoom_and_pan(v, img, fit, origin,
               ImGui::IsWindowHovered() && ImGui::IsMouseHoveringRect(origin, far));
  if (v.zoom != zoom || v.x0 != x0 || v.y0 != y0) {
    // The other view follows: both show the face in about the same place, and
    // the panel asks for each marker in one view, then in the other.
    CameraViewState& other = views[1 - c];
    other.zoom = v.zoom;
    other.x0 = v.x0;
    other.y0 = v.y0;
    if (s.views[1 - c].width > 0) other.scale = other.rect.w / s.views[1 - c].width * other.zoom;
  }
  const float iw = static_cast<float>(img.width), ih = static_cast<float>(img.height);
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(v.texture)), size,
               {v.x0 / iw, v.y0 / ih}, {(v.x0 + iw / v.zoom) / iw, (v.y0 + ih / v.zoom) / ih});
  const bool hovered = ImGui::IsItemHovered();
  const auto on_screen = [&](float x, float y) {
    return ImVec2{origin.x + (x - v.x0) * v.scale, origin.y + (y - v.y0) * v.scale};
  };
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, far, true);
  const ImVec2 mouse = ImGui::GetMousePos();
  const float mx = v.x0 + (mouse.x - origin.x) / v.scale;
  const float my = v.y0 + (mouse.y - origin.y) / v.scale;
  if (v.show_truth) {
    for (const MarkerView& t : img.truth) {
      const ImVec2 p = on_screen(t.x, t.y);
      dl->AddLine({p.x - 3, p.y}, {p.x + 3, p.y}, IM_COL32(255, 255, 255, 200));
      dl->AddLine({p.x, p.y - 3}, {p.x, p.y + 3}, IM_COL32(255, 255, 255, 200));
    }
  }
  // Markers, each labelled with its feature point and confidence where the
  // label has room in the view, on no other label and no other marker; the
  // others go without (zoom in, or hover the marker, for them). A lost
  // marker's label (red, so it is found and placed again) comes first, room or
  // not, then the one under the mouse.
  int near = -1;
  float near_d = 8.0f / v.scale;
  std::vector<ScreenRect> circles(img.markers.size());  // what a label must not cover
  std::vector<int> order;                               // the markers to label
  for (size_t m = 0; m < img.markers.size(); ++m) {
    const MarkerView& mk = img.markers[m];
    if (mk.state == 0 || mk.state == 3) continue;  // unplaced, or not visible in this view
    const bool lost = mk.state == 2;
    const ImVec2 p = on_screen(mk.x, mk.y);
    dl->AddCircle(p, lost ? 7.0f : 4.5f, marker_colour(lost), 12, lost ? 2.5f : 1.5f);
    circles[m] = {p.x - 5, p.y - 5, 10, 10};
    const float d = std::hypot(mk.x - mx, mk.y - my);
    if (d < near_d) near_d = d, near = static_cast<int>(m);
    if ((lost || v.show_labels) && m < s.marker_names.size()) order.push_back(static_cast<int>(m));
  }
  const auto rank = [&](int m) {
    return img.markers[static_cast<size_t>(m)].state == 2 ? 0 : m == near ? 1 : 2;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rank(a) < rank(b); });
  // Where a label may go: right of its marker, left, above or below; the first
  // inside the view that covers no other label and no other marker.
  const auto overlap = [](const ScreenRect& a, const ScreenRect& b) {
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
  };
  v.labels.clear();
  for (const int m : order) {
    const MarkerView& mk = img.markers[static_cast<size_t>(m)];
    const std::string& name = s.marker_names[static_cast<size_t>(m)];
    char label[48];
    std::snprintf(label, sizeof label, "%s %.2f", name.substr(0, name.find(' ')).c_str(),
                  mk.confidence);
    const ImVec2 p = on_screen(mk.x, mk.y);
    const ImVec2 t = ImGui::CalcTextSize(label);
    const ScreenRect places[4] = {{p.x + 7, p.y - t.y / 2, t.x, t.y},
                                  {p.x - 7 - t.x, p.y - t.y / 2, t.x, t.y},
                                  {p.x - t.x / 2, p.y - 6 - t.y, t.x, t.y},
                                  {p.x - t.x / 2, p.y + 6, t.x, t.y}};
    const bool lost = mk.state == 2;
    for (const ScreenRect& r : places) {
      bool free = r.x >= origin.x && r.y >= origin.y && r.x + r.w <= far.x && r.y + r.h <= far.y &&
                  std::none_of(v.labels.begin(), v.labels.end(),
                               [&](const MarkerLabel& o) { return overlap(r, o.rect); });
      for (size_t o = 0; free && o < img.markers.size(); ++o)
        free = static_cast<int>(o) == m || img.markers[o].state == 0 || img.markers[o].state == 3 ||
               !overlap(r, circles[o]);
      if (!free && !(lost && &r == &places[3])) continue;  // a lost one's goes below at the last
      dl->AddRectFilled({r.x - 1, r.y}, {r.x + r.w + 1, r.y + r.h}, IM_COL32(0, 0, 0, 150));
      dl->AddText({r.x, r.y}, marker_colour(lost), label);
      v.labels.push_back({m, r});
      break;
    }
  }
  // Where the marker asked for in this view can be, from where the other view
  // has it (calibrated cameras only): it lies on this curve,
  // drawn over the labels.
  if (!s.markers_ready && s.next_camera == c && img.guide.size() >= 2) {
    std::vector<ImVec2> line;
    line.reserve(img.guide.size());
    for (const ImagePoint& g : img.guide) line.push_back(on_screen(g.x, g.y));
    dl->AddPolyline(line.data(), static_cast<int>(line.size()), IM_COL32(255, 220, 80, 140), 0,
                    1.0f);
    if (img.suggestion) {  // the marker found there: Enter places it
      const ImVec2 p = on_screen(img.suggestion->x, img.suggestion->y);
      dl->AddCircle(p, 9.0f, IM_COL32(255, 220, 80, 255), 16, 2.0f);
      const ImVec2 t = ImGui::CalcTextSize("Enter"), at{p.x + 11, p.y - 18};
      dl->AddRectFilled({at.x - 1, at.y}, {at.x + t.x + 1, at.y + t.y}, IM_COL32(0, 0, 0, 170));
      dl->AddText(at, IM_COL32(255, 220, 80, 255), "Enter");
    }
  }
  char tip[200] = "";
  const bool near_lost = near >= 0 && img.markers[static_cast<size_t>(near)].state == 2;
  if (near >= 0) {
    const MarkerView& mk = img.markers[static_cast<size_t>(near)];
    const bool may_leave_out = near_lost && s.markers_ready && !needed(s, near);
    std::snprintf(tip, sizeof tip, "%s, confidence %.2f%s%s",
                  s.marker_names[static_cast<size_t>(near)].c_str(), mk.confidence,
                  near_lost ? "\nLOST: click to place it again" : "\ndrag to correct",
                  may_leave_out ? "; N: this view cannot see it" : "");
  }
  // The marker the panel asks for next, in this view.
  const bool asking = !s.markers_ready && s.next_camera == c &&
                      s.next_marker < static_cast<int>(s.marker_names.size());
  if (asking) dl->AddRect(origin, far, IM_COL32(255, 220, 80, 255), 0, 0, 2.5f);
  const bool exact = ImGui::GetIO().KeyShift;
  if (hovered && !v.panning && (asking || v.dragging >= 0 || near >= 0))
    loupe(v, c, img, mx, my, tip);
  // While a marker is asked for, N is for that one (draw_cameras).
  if (hovered && near_lost && s.markers_ready && !needed(s, near) && key_n_pressed())
    out.push_back(MarkNotVisible{c, near});
  if (hovered) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      if (near_lost) {
        out.push_back(PlaceMarker{c, near, mx, my, exact, img.slot});  // a lost one: placed again
      } else if (near >= 0) {
        v.dragging = near;  // drag to correct
      } else if (asking) {
        out.push_back(PlaceMarker{c, s.next_marker, mx, my, exact, img.slot});
      }
    }
    if (v.dragging >= 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f)) {
      dl->AddCircle(mouse, 6, IM_COL32(255, 220, 80, 255), 12, 2);
    }
  }
  dl->PopClipRect();
  if (v.dragging >= 0 && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    out.push_back(PlaceMarker{c, v.dragging, mx, my, exact, img.slot});
    v.dragging = -1;
  }
  ImGui::EndGroup();
}

}  // namespace

void draw_cameras(const PanelSnapshot& s, CameraViewState views[2], Controls& controls,
                  std::vector<PanelCommand>& out) {
  // Those the operator said a view cannot see: "2.14 (right)".
  std::string not_visible;
  int not_visible_n = 0;
  for (int c = 0; c < 2; ++c)
    for (size_t m = 0; m < s.views[c].markers.size() && m < s.marker_names.size(); ++m)
      if (s.views[c].markers[m].state == 3) {
        const std::string& name = s.marker_names[m];
        not_visible += (not_visible.empty() ? "" : ", ") + name.substr(0, name.find(' ')) +
                       (c == 0 ? " (left)" : " (right)");
        ++not_visible_n;
      }
  const bool asking = !s.markers_ready && s.next_marker < static_cast<int>(s.marker_names.size());
  if (asking) {
    const std::optional<ImagePoint>& found = s.views[s.next_camera].suggestion;
    // Found on the picture shown: placed there as a click is (snapped, and
    // followed to the newest picture).
    if (found && key_enter_pressed())
      out.push_back(PlaceMarker{s.next_camera, s.next_marker, found->x, found->y, false,
                                s.views[s.next_camera].slot});
    // The prompt, its hint in brackets where the line has room for it, and what
    // follows it on the same line where that has room too (never cut off).
    char prompt[160];
    std::snprintf(prompt, sizeof prompt, "Click the %s in the %s view",
                  s.marker_names[static_cast<size_t>(s.next_marker)].c_str(),
                  s.next_camera == 0 ? "left" : "right");
    const char* hint = found ? " (Enter: where it is circled)" : " (Shift: exactly)";
    const bool need = needed(s, s.next_marker);
    const ImGuiStyle& style = ImGui::GetStyle();
    const float after =
        style.ItemSpacing.x +
        (need ? ImGui::CalcTextSize("(needed in both views)").x
              : ImGui::CalcTextSize("Not visible here (N)").x + 2 * style.FramePadding.x);
    const float room = ImGui::GetContentRegionAvail().x, text = ImGui::CalcTextSize(prompt).x;
    const bool with_hint = text + ImGui::CalcTextSize(hint).x + after <= room;
    ImGui::TextColored({1, 0.85f, 0.3f, 1}, "%s%s", prompt, with_hint ? hint : "");
    if (with_hint || text + after <= room) ImGui::SameLine();
    if (need) {
      // N is refused with the reason (LiveFaceTracker), the same as this says.
      if (key_n_pressed()) out.push_back(MarkNotVisible{s.next_camera, s.next_marker});
      ImGui::TextDisabled("(needed in both views)");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "The lip parameters, or the head frame they are measured in, need this marker in\n"
            "both views: turn the camera, or the speaker's head, until this view shows it");
    } else {
      if (ImGui::SmallButton("Not visible here (N)") || key_n_pressed())
        out.push_back(MarkNotVisible{s.next_camera, s.next_marker});
      mark_control(controls, "Not visible here");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "This view cannot see the marker (past the face's edge, behind the nose): it is\n"
            "left out here and tracked in the other view only, with no 3D; the lips do not\n"
            "need it");
    }
  } else if (s.markers_ready) {
    if (not_visible_n > 0) {
      ImGui::TextColored({0.5f, 1, 0.5f, 1},
                         "All markers placed, %d not visible in a view. Drag one to correct it; a "
                         "red one is lost: click it.",
                         not_visible_n);
    } else {
      ImGui::TextColored({0.5f, 1, 0.5f, 1},
                         "All markers placed. Drag one to correct it; a red one is lost: click it "
                         "to place it again.");
    }
  }
  if (s.simulated) {
    if (ImGui::SmallButton("Place all from the simulated rig"))
      out.push_back(PlaceAllFromSimulation{});
    ImGui::SameLine();
    if (ImGui::Checkbox("truth", &views[0].show_truth)) views[1].show_truth = views[0].show_truth;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Show where the simulated markers really are (white crosses)");
    ImGui::SameLine();
  }
  if (ImGui::SmallButton("Clear markers")) out.push_back(ClearMarkers{});
  ImGui::SameLine();
  if (not_visible_n > 0) {
    char ask[32];
    std::snprintf(ask, sizeof ask, "Ask again (%d)", not_visible_n);
    if (ImGui::SmallButton(ask)) out.push_back(AskAgainNotVisible{});
    mark_control(controls, "Ask again");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Not visible: %s\nAsk for them again, to click them in those views",
                        not_visible.c_str());
    ImGui::SameLine();
  }
  bool hold = s.hold_pictures;
  if (ImGui::Checkbox("hold (H)", &hold)) out.push_back(HoldPictures{hold});
  mark_control(controls, "hold");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Hold both pictures still and click the markers on them while the speaker\n"
        "moves; let go and the tracker follows the face through the video it\n"
        "missed (the last %.0f s are kept)",
        s.video_kept_s);
  ImGui::SameLine();
  if (ImGui::Checkbox("labels", &views[0].show_labels)) views[1].show_labels = views[0].show_labels;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Each marker's feature point and confidence where there is room beside it;\n"
        "zoom in, or hold the mouse over a marker, for the others");
  ImGui::SameLine();
  if (views[0].zoom > 1 || views[1].zoom > 1) {
    if (ImGui::SmallButton("Whole pictures")) {
      for (int c = 0; c < 2; ++c) views[c].zoom = 1, views[c].x0 = views[c].y0 = 0;
    }
    mark_control(controls, "Whole pictures");
  } else {
    static const char* hint = "wheel: zoom, right button: drag";
    if (ImGui::CalcTextSize(hint).x <= ImGui::GetContentRegionAvail().x) {
      ImGui::TextDisabled("%s", hint);
    } else {  // a narrow panel: the hint on demand
      ImGui::TextDisabled("(?)");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", hint);
    }
  }
  // Always a line, so that the views do not move when the measure starts.
  if (s.pictures_held && s.held_s > s.video_kept_s) {
    ImGui::TextColored({1, 0.4f, 0.4f, 1},
                       "Held %.0f s, over the %.0f s of video kept: letting go, the tracker "
                       "jumps; check the markers",
                       s.held_s, s.video_kept_s);
  } else if (s.pictures_held) {
    ImGui::TextColored({1, 0.85f, 0.3f, 1},
                       "Held %.1f s: click on the still pictures; H lets go, and tracking catches "
                       "up",
                       s.held_s);
  } else if (s.hold_pictures) {
    ImGui::TextDisabled("holding the pictures: waiting for a picture from every camera");
  } else if (s.measured_valid) {
    ImGui::Text("measured v1 %.1f  v2 %.1f  v3 %.1f  v4 %.1f mm", s.measured_lips[0],
                s.measured_lips[1], s.measured_lips[2], s.measured_lips[3]);
  } else {
    ImGui::TextDisabled(
        "measured lips: once every marker is placed in both views (or not visible)");
  }
  const float w = (ImGui::GetContentRegionAvail().x - 10) / 2;
  view(0, s, views, w, out);
  ImGui::SameLine();
  view(1, s, views, w, out);
}

void draw_live(const PanelSnapshot& s, std::vector<PanelCommand>& out) {
  bool live = s.live, causal = s.causal, audio = s.audio_out;
  if (ImGui::Checkbox("live lip-sync", &live)) out.push_back(SetLive{live});
  ImGui::SameLine();
  if (ImGui::Checkbox("causal (no look-ahead)", &causal)) out.push_back(SetCausal{causal});
  ImGui::SameLine();
  if (ImGui::Checkbox("play the audio, delayed to match", &audio))
    out.push_back(SetAudioOut{audio});
  ImGui::Text("latency %.0f ms (95%% %.0f ms), look-ahead %.0f ms   %s", s.latency_ms,
              s.latency_p95_ms, s.lookahead_ms, s.audio_out_status.c_str());
  if (s.scores.empty()) {
    ImGui::TextDisabled("Evaluate (Model tab) measures what the causal mode costs in accuracy.");
  } else {  // the mean row
    const ScoreLine& m = s.scores.back();
    ImGui::TextDisabled("held out: paper's mode rho %.3f eps %.3f, causal rho %.3f eps %.3f", m.rho,
                        m.eps, m.causal_rho, m.causal_eps);
  }
  static const char* names[4] = {"v1 width", "v2 opening", "v3 jaw", "v4 lower lip"};
  const float h = (ImGui::GetContentRegionAvail().y - 8) / 4 - 4;
  for (int p = 0; p < 4; ++p) {
    char overlay[48];
    std::snprintf(overlay, sizeof overlay, "%s %+.1f mm", names[p], s.lips[static_cast<size_t>(p)]);
    ImGui::PlotLines(names[p] + 3, s.history[p].data(), static_cast<int>(s.history[p].size()), 0,
                     overlay, -8, 16, {ImGui::GetContentRegionAvail().x, std::max(20.0f, h)});
  }
}

void face_area(const PanelSnapshot& s, ImVec2 size, ScreenRect& face, FaceOrbit& orbit) {
  orbit = {s.face_yaw, s.face_pitch, s.face_distance};
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("face", size);  // the face is drawn here, under the panel
  face = {at.x, at.y, size.x, size.y};
  if (ImGui::IsItemHovered() || ImGui::IsItemActive()) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
      const ImVec2 d = ImGui::GetIO().MouseDelta;
      orbit.yaw -= d.x * 0.4f;
      orbit.pitch = std::clamp(orbit.pitch + d.y * 0.3f, -60.0f, 60.0f);
    }
    const float wheel = ImGui::GetIO().MouseWheel;
    if (wheel != 0)
      orbit.distance = std::clamp(orbit.distance * (1 - 0.1f * wheel), 250.0f, 1500.0f);
  }
}

void send_orbit(const PanelSnapshot& s, const FaceOrbit& o, std::vector<PanelCommand>& out) {
  if (o.yaw != s.face_yaw || o.pitch != s.face_pitch || o.distance != s.face_distance)
    out.push_back(OrbitFace{o.yaw, o.pitch, o.distance});
}

void draw_face(const PanelSnapshot& s, ScreenRect& face, Controls& controls,
               std::vector<PanelCommand>& out, bool& presenting) {
  const float w = ImGui::GetContentRegionAvail().x;
  FaceOrbit o;
  face_area(s, {w, w * s.face_aspect}, face, o);
  ImGui::SliderFloat("turn", &o.yaw, -180, 180, "%.0f deg");
  ImGui::SliderFloat("tilt", &o.pitch, -60, 60, "%.0f deg");
  ImGui::SliderFloat("zoom", &o.distance, 250, 1500, "%.0f mm");
  send_orbit(s, o, out);
  ImGui::TextDisabled("drag to turn, wheel to zoom   %.0f fps", s.ui_fps);
  if (ImGui::Button("Present (F)")) presenting = true;
  mark_control(controls, "Present");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The face alone, filling the window, for the audience; F or Esc comes back");
}

}  // namespace speechface::ui::detail
