// The panel's window: GLFW + OpenGL 3.3 core + Dear ImGui on the calling
// (main) thread, paced to 60 frames a second, closed by its close button,
// Ctrl-C or SIGTERM. A frame: poll(), draw GL and ImGui between new_frame()
// and render(), flush(), then present() and pace(); live, pace_to_news()
// before render() instead, so that what comes is drawn at once. Between
// flush() and present() the next frame's ImGui may be built (poll(),
// new_frame() and the UI code), while this one is rasterised.
#pragma once

#include <array>
#include <chrono>
#include <functional>

#include "render/offscreen.h"
#include "ui/operator_panel.h"

struct GLFWwindow;

namespace speechface::app {

class PanelWindow {
 public:
  // Throws with what to do when there is no display or no OpenGL 3.3.
  PanelWindow(int width, int height, const char* title);
  ~PanelWindow();
  PanelWindow(const PanelWindow&) = delete;
  PanelWindow& operator=(const PanelWindow&) = delete;

  bool should_close() const;
  // Takes the window off the screen (closing: what is left to finish goes on
  // behind it).
  void hide();
  void poll();
  void new_frame();  // ImGui's
  // Clears the back buffer, calls `beneath` (the face, drawn into its
  // rectangle), and renders ImGui over it.
  void render(const std::function<void()>& beneath = {});
  // A rectangle in ImGui's screen pixels (top left origin) in framebuffer
  // pixels from the bottom left, as glViewport takes it: x, y, width, height.
  std::array<int, 4> framebuffer_rect(const ui::ScreenRect& r) const;
  // The back buffer as it will be shown (after render()).
  render::RgbImage read_back() const;
  // Starts rasterising what render() queued, without waiting for it.
  void flush();
  void present();  // swaps
  // Full screen on the primary monitor, or back to the window as it was.
  void set_fullscreen(bool on);
  bool fullscreen() const;
  std::array<int, 2> size() const;  // in screen pixels
  // Sleeps out the rest of the 1/60 s frame when swapping does not wait for
  // the display (a virtual framebuffer).
  void pace();
  // Live: the frame goes when `wait_for_news` returns (something new to show
  // has come, or the deadline it is given has passed): half a frame after the
  // last one at the earliest, a frame and kLate after it at the latest.
  void pace_to_news(
      const std::function<void(std::chrono::steady_clock::time_point)>& wait_for_news);
  static constexpr std::chrono::microseconds kFrame{16667};
  static constexpr std::chrono::milliseconds kLate{3};

 private:
  GLFWwindow* window_ = nullptr;
  std::array<int, 4> windowed_{};  // x, y, width, height before full screen
  std::chrono::steady_clock::time_point frame_start_;
  std::chrono::steady_clock::duration oversleep_{};  // the last sleep's, taken off the next
};

// True when a window can be opened here (an X or Wayland display answers).
bool display_available();

}  // namespace speechface::app
