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

// A marker's label as drawn on a camera view (screen pixels).
struct MarkerLabel {
  int marker = 0;
  ScreenRect rect;
};

// Where a camera view was drawn and which part of the picture it shows: image
// pixel (x, y) is at screen (rect.x + (x - image_x0) * scale, rect.y + (y -
// image_y0) * scale). Zoomed out fully, image_x0 = image_y0 = 0.
struct ViewPlacement {
  ScreenRect rect;
  float scale = 1;  // screen pixels per image pixel
  float image_x0 = 0, image_y0 = 0;
  std::vector<MarkerLabel> labels;  // the labels drawn, none on another
};

class OperatorPanel {
 public:
  OperatorPanel();
  ~OperatorPanel();
  OperatorPanel(const OperatorPanel&) = delete;
  OperatorPanel& operator=(const OperatorPanel&) = delete;

  void draw(const PanelSnapshot& snapshot, std::vector<PanelCommand>& commands);
  // Where camera `c`'s picture was drawn last frame and what part of it
  // showed: for tools and tests that click.
  ViewPlacement view(int c) const;
  // The rectangle left for the face last frame (screen pixels; empty when hidden).
  ScreenRect face_rect() const;
  // Whether it shows the face alone, for an audience (the Face window's
  // Present button, or F; F or Esc comes back).
  bool presenting() const;
  void set_presenting(bool on);
  // Where the controls that tools and tests press were drawn last frame, by
  // label: tabs as "tab:Devices", items of an open list as "frame rate/30 fps",
  // the Model tab's tick box of a take as "take:<id>".
  const std::map<std::string, ScreenRect>& controls() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace speechface::ui
