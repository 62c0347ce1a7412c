// The operator panel (Dear ImGui): session tabs (devices, recording,
// calibration, model), the two camera views with marker placement by click,
// the live lip-sync plot and the face. Call draw() between ImGui::NewFrame()
// and ImGui::Render(), on the thread that owns the GL context (ImGui's rule:
// all its calls on one thread). It uploads camera pictures to textures and
// draws; everything it would change goes out as commands.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ui/panel_model.h"

namespace speechface::ui {

struct ScreenRect {
  float x = 0, y = 0, w = 0, h = 0;
};

class OperatorPanel {
 public:
  OperatorPanel();
  ~OperatorPanel();
  OperatorPanel(const OperatorPanel&) = delete;
  OperatorPanel& operator=(const OperatorPanel&) = delete;

  void draw(const PanelSnapshot& snapshot, std::vector<PanelCommand>& commands);
  // Where camera `c`'s picture was drawn last frame (screen pixels), and its
  // scale (screen pixels per image pixel): for tools and tests that click.
  ScreenRect view_rect(int c) const;
  float view_scale(int c) const;
  // The rectangle left for the face last frame (screen pixels; empty when hidden).
  ScreenRect face_rect() const;
  // Where the controls that tools and tests press were drawn last frame, by
  // label: tabs as "tab:Devices", items of an open list as "frame rate/30 fps".
  const std::map<std::string, ScreenRect>& controls() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace speechface::ui
