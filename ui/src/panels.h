// The panels of the operator panel, each a function drawing from the snapshot.
#pragma once

#include <imgui.h>

#include <map>
#include <string>
#include <vector>

#include "ui/operator_panel.h"

namespace speechface::ui::detail {

struct CameraViewState {
  // Two textures, written in turn: a picture goes into the one the frame still
  // being rasterised does not read (writing that one would wait for it).
  struct Texture {
    unsigned id = 0;
    int w = 0, h = 0, channels = 0;
  };
  Texture textures[2];
  unsigned texture = 0;  // the one shown: the newest picture
  uint64_t uploaded_version = UINT64_MAX;
  ScreenRect rect;
  float scale = 1;                  // screen pixels per image pixel, zoom included
  float zoom = 1;                   // 1: the whole picture; the wheel zooms in up to 8 times
  float x0 = 0, y0 = 0;             // the image pixel at the view's top left corner
  bool panning = false;             // the right button drags the picture
  int dragging = -1;                // marker being dragged
  bool show_truth = false;          // the simulated rig's true marker centres, as crosses
  bool show_labels = true;          // each marker's feature point and confidence
  std::vector<MarkerLabel> labels;  // drawn last frame, none on another
  float loupe_w = 0;                // the loupe's width last frame
};

// What the operator typed into the calibration form.
struct CalibrationForm {
  bool filled = false;  // from the rig's board, once
  int cols = 9, rows = 6;
  float square_mm = 25;
};

// The devices the operator is choosing (Devices tab), as typed or picked.
struct DeviceForm {
  char cameras[2][192] = {};
  char microphone[192] = {};
  double frame_rate = 60;
  // What the form was last filled from: it is refilled when the devices in use change.
  std::vector<std::string> filled_from_cameras;
  std::string filled_from_microphone;
  double filled_from_rate = -1;
};

// Controls drawn this frame, by name (OperatorPanel::controls).
using Controls = std::map<std::string, ScreenRect>;
// Records the last item drawn as `name`.
void mark_control(Controls& controls, const std::string& name);

void draw_devices(const PanelSnapshot& s, DeviceForm& form, Controls& controls,
                  std::vector<PanelCommand>& out);
void draw_recording(const PanelSnapshot& s, std::vector<PanelCommand>& out);
void draw_calibration(const PanelSnapshot& s, CalibrationForm& form,
                      std::vector<PanelCommand>& out);
void draw_model(const PanelSnapshot& s, Controls& controls, std::vector<PanelCommand>& out);
void draw_cameras(const PanelSnapshot& s, CameraViewState views[2], Controls& controls,
                  std::vector<PanelCommand>& out);
void draw_live(const PanelSnapshot& s, std::vector<PanelCommand>& out);
// The face's view as the mouse turns and zooms it.
struct FaceOrbit {
  float yaw = 0, pitch = 0, distance = 560;
};
// Leaves `face` (size `size`, at the cursor) for the application to draw the
// face in; dragging turns it and the wheel zooms, from the snapshot's view.
void face_area(const PanelSnapshot& s, ImVec2 size, ScreenRect& face, FaceOrbit& orbit);
// Sends the view when the mouse changed it.
void send_orbit(const PanelSnapshot& s, const FaceOrbit& orbit, std::vector<PanelCommand>& out);
// The Face window: the face, its view's sliders, and the button that sets `presenting`.
void draw_face(const PanelSnapshot& s, ScreenRect& face, Controls& controls,
               std::vector<PanelCommand>& out, bool& presenting);
// The microphone's level, -60..0 dBFS, as a bar `width` wide (-1: all there is).
void level_meter(const PanelSnapshot& s, float width);
// The presenter's view: the face filling the window, and a status line.
void draw_presenting(const PanelSnapshot& s, ScreenRect& face, Controls& controls,
                     std::vector<PanelCommand>& out);

}  // namespace speechface::ui::detail
