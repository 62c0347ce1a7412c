// The operator panel as an application window: GLFW + OpenGL 3.3 core + Dear
// ImGui on the main thread, the face rendered into a texture each frame, the
// live session's workers behind it. Headless runs (tests, demos) give a frame
// count, a screenshot and a state file the tools can read.
#pragma once

#include <filesystem>
#include <string>

#include "live_session.h"

namespace speechface::app {

struct PanelAppOptions {
  LiveOptions live;
  int frames = 0;          // stop after this many frames (0: when the window closes)
  std::string screenshot;  // PNG of the last frame
  std::string state_file;  // JSON of the panel's state, written ten times a second and at the end
  int width = 1600;
  int height = 900;
  bool simulated_rig = false;   // --sim: the virtual devices, whatever else was asked for
  bool wait_for_model = false;  // start counting frames once the lip-sync model is live
  bool present = false;         // start with the face alone, for an audience
  bool fullscreen = false;      // start filling the screen
};

// ~/speechface-session: where the panel keeps takes, corpus and models.
std::filesystem::path default_session_dir();

// Returns the process exit code.
int run_panel(const PanelAppOptions& options);

}  // namespace speechface::app
