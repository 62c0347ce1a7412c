#include "panel_app.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <nlohmann/json.hpp>

#include "assets.h"
#include "panel_window.h"
#include "render/face_renderer.h"
#include "render/fap_deformer.h"
#include "render/lip_faps.h"
#include "render/offscreen.h"
#include "render/window_region.h"
#include "ui/operator_panel.h"

namespace speechface::app {
namespace {

// Where a frame's time goes, averaged over the last second. face: deforming
// the mesh for the newest lips; ui: building the panel and queuing the frame's
// GL work; swap: waiting for what is left of its rasterising (llvmpipe does it
// on its own threads, while the next frame's panel is built) and showing it.
struct FrameCost {
  double poll_ms = 0, face_ms = 0, ui_ms = 0, swap_ms = 0;
};

void write_state(const std::string& path, const ui::PanelSnapshot& s,
                 const ui::OperatorPanel& panel, const PanelWindow& window, int64_t frames,
                 const FrameCost& cost, const std::deque<double>& fps_seconds) {
  nlohmann::json j;
  j["frames"] = frames;
  j["ui_fps"] = s.ui_fps;
  j["fps_seconds"] = fps_seconds;
  j["frame_ms"] = {
      {"poll", cost.poll_ms}, {"face", cost.face_ms}, {"ui", cost.ui_ms}, {"swap", cost.swap_ms}};
  j["simulated"] = s.simulated;
  const auto found = [](const std::vector<ui::FoundDeviceLine>& devices) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& d : devices) a.push_back({{"spec", d.spec}, {"description", d.description}});
    return a;
  };
  j["devices"] = {{"cameras", s.camera_specs},
                  {"microphone", s.microphone_spec},
                  {"frame_rate", s.frame_rate},
                  {"running", s.devices_running},
                  {"changing", s.devices_changing}};
  j["found_cameras"] = found(s.found_cameras);
  j["found_microphones"] = found(s.found_microphones);
  j["views"] = nlohmann::json::array();
  j["markers"] = nlohmann::json::array();
  j["truth"] = nlohmann::json::array();
  for (int c = 0; c < 2; ++c) {
    const ui::ViewPlacement v = panel.view(c);
    nlohmann::json labels = nlohmann::json::array();
    for (const auto& l : v.labels)
      labels.push_back({{"marker", l.marker},
                        {"x", l.rect.x},
                        {"y", l.rect.y},
                        {"w", l.rect.w},
                        {"h", l.rect.h}});
    j["views"].push_back(
        {{"x", v.rect.x},
         {"y", v.rect.y},
         {"w", v.rect.w},
         {"h", v.rect.h},
         {"scale", v.scale},
         {"image_x0", v.image_x0},
         {"image_y0", v.image_y0},
         {"image_width", s.views[c].width},
         {"image_height", s.views[c].height},
         {"labels", labels},
         {"guide_points", s.views[c].guide.size()},
         {"suggestion", s.views[c].suggestion ? nlohmann::json{{"x", s.views[c].suggestion->x},
                                                               {"y", s.views[c].suggestion->y}}
                                              : nlohmann::json()}});
    nlohmann::json m = nlohmann::json::array();
    for (const auto& mk : s.views[c].markers)
      m.push_back({{"state", mk.state}, {"x", mk.x}, {"y", mk.y}, {"confidence", mk.confidence}});
    j["markers"].push_back(m);
    nlohmann::json t = nlohmann::json::array();
    for (const auto& mk : s.views[c].truth) t.push_back({{"x", mk.x}, {"y", mk.y}});
    j["truth"].push_back(t);
  }
  const auto rect = [](const ui::ScreenRect& r) {
    return nlohmann::json{{"x", r.x}, {"y", r.y}, {"w", r.w}, {"h", r.h}};
  };
  j["face"] = rect(panel.face_rect());
  j["presenting"] = panel.presenting();
  j["fullscreen"] = s.fullscreen;
  const auto [w, h] = window.size();
  j["window"] = {{"w", w}, {"h", h}};
  j["controls"] = nlohmann::json::object();
  for (const auto& [name, r] : panel.controls()) j["controls"][name] = rect(r);
  j["next_marker"] = s.next_marker;
  j["next_camera"] = s.next_camera;
  j["markers_ready"] = s.markers_ready;
  j["pictures_held"] = s.pictures_held;
  j["live"] = s.live;
  j["causal"] = s.causal;
  j["latency_ms"] = s.latency_ms;
  j["latency_p95_ms"] = s.latency_p95_ms;
  j["lookahead_ms"] = s.lookahead_ms;
  j["predictions"] = s.history[0].size();
  j["lips"] = s.lips;
  j["measured_valid"] = s.measured_valid;
  j["recording"] = s.recording;
  j["chessboard_held"] = s.chessboard_held;
  j["chessboard_pairs"] = s.chessboard_pairs;
  j["calibration"] = s.calibration_summary;
  j["job"] = s.job;
  j["model_job"] = s.model_job;
  j["model_job_stopping"] = s.model_job_stopping;
  j["model_log"] = s.job_log;  // the Model tab's last line
  j["message"] = s.message;
  j["cameras"] = nlohmann::json::array();
  for (const auto& c : s.cameras)
    j["cameras"].push_back({{"id", c.id},
                            {"running", c.running},
                            {"fps", c.fps},
                            {"frames", c.frames},
                            {"dropped", c.dropped}});
  j["takes"] = nlohmann::json::array();
  for (const auto& t : s.takes)
    j["takes"].push_back({{"id", t.id},
                          {"speaker", t.speaker},
                          {"sentence", t.sentence},
                          {"repetition", t.repetition},
                          {"status", t.status},
                          {"frames", t.frames},
                          {"tracked", t.tracked},
                          {"chosen", t.chosen}});
  j["script"] = {{"sentences", s.script},
                 {"takes", s.schedule.size()},
                 {"position", s.schedule_position},
                 {"prompt", s.prompt},
                 {"prompt_recorded", s.prompt_recorded},
                 {"recorded", s.schedule_recorded}};
  const std::string tmp = path + ".tmp";
  std::ofstream(tmp) << j.dump(2) << '\n';
  std::filesystem::rename(tmp, path);
}

}  // namespace

std::filesystem::path default_session_dir() {
  const char* home = std::getenv("HOME");
  return std::filesystem::path(home && *home ? home : "/tmp") / "speechface-session";
}

int run_panel(const PanelAppOptions& o) {
  PanelWindow window(o.width, o.height, "speechface");
  LiveSession session(o.live);
  const render::FaceModel face = render::make_default_face(0.55f);  // light for software GL
  render::FaceRenderer renderer(face, asset_path("shaders"));
  const render::FapDeformer deformer(face);
  render::WindowRegionTarget target(render::live_antialiasing());
  ui::OperatorPanel panel;
  panel.set_presenting(o.present);
  window.set_fullscreen(o.fullscreen);
  ui::PanelSnapshot snap;
  std::vector<ui::PanelCommand> commands;
  std::vector<glm::vec3> positions;
  render::FaceView view;
  view.distance_mm = 560;
  const float bg[3] = {0.13f, 0.14f, 0.17f};
  if (o.wait_for_model) session.wait_for_model(60);
  int64_t frames = 0;
  using Clock = std::chrono::steady_clock;
  auto last_state = Clock::now();
  auto fps_mark = last_state;
  int fps_frames = 0;
  double ui_fps = 0;
  FrameCost cost, cost_sum;
  std::deque<double> fps_seconds;  // the frame rate of each of the last ten seconds
  const auto ms = [](auto a, auto b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  // A frame's panel is built while the frame before it is still being
  // rasterised: software GL (llvmpipe) does that on its own threads once the
  // frame is flushed, so the two overlap, and the swap that shows a frame waits
  // only for what is left of it.
  const auto build_panel = [&] {
    const auto start = Clock::now();
    window.poll();
    const auto t_poll = Clock::now();
    session.snapshot(snap);
    snap.face_yaw = view.yaw_deg;
    snap.face_pitch = view.pitch_deg;
    snap.face_distance = view.distance_mm;
    snap.ui_fps = ui_fps;
    snap.fullscreen = window.fullscreen();
    window.new_frame();
    commands.clear();
    panel.draw(snap, commands);
    cost_sum.poll_ms += ms(start, t_poll);
    cost_sum.ui_ms += ms(t_poll, Clock::now());
  };
  build_panel();
  while (!window.should_close()) {
    // Live, the face waits for the next prediction, so that drawing and showing
    // it is all that comes between the two (the next frame's panel is built
    // while this one is rasterised); otherwise the frame is paced at its end,
    // so that the next one starts with the newest input.
    const bool live = session.lips_coming();
    if (live) window.pace_to_news([&](Clock::time_point t) { session.wait_for_new_lips(t); });
    // The face, with the newest lips (read as late as can be), where the panel left room.
    const auto t_face = Clock::now();
    int64_t audio_ns = 0;
    const auto lips = session.face_lips(&audio_ns);
    deformer.apply(render::lips_to_faps(lips, face.fapu, 0, deformer.lower_lip_per_jaw()),
                   positions);
    renderer.update(positions);
    const auto t_faced = Clock::now();
    const auto [fx, fy, fw, fh] = window.framebuffer_rect(panel.face_rect());
    window.render([&] {
      if (fw <= 0 || fh <= 0) return;
      target.begin(fx, fy, fw, fh, view);
      renderer.draw(view, bg);
      target.end();
    });
    window.flush();  // rasterising starts
    const auto t_ui = Clock::now();
    ++frames;
    const bool last = o.frames > 0 && frames >= o.frames;
    if (last && !o.screenshot.empty()) render::write_png(o.screenshot, window.read_back());
    cost_sum.face_ms += ms(t_face, t_faced);
    cost_sum.ui_ms += ms(t_faced, t_ui);
    for (const auto& c : commands) {
      if (const auto* orbit = std::get_if<ui::OrbitFace>(&c)) {
        view.yaw_deg = orbit->yaw;
        view.pitch_deg = orbit->pitch;
        view.distance_mm = orbit->distance;
      } else if (const auto* full = std::get_if<ui::SetFullscreen>(&c)) {
        window.set_fullscreen(full->on);
      } else {
        session.handle(c);
      }
    }
    ++fps_frames;
    const auto now = Clock::now();
    if (now - fps_mark >= std::chrono::seconds(1)) {
      ui_fps = fps_frames / std::chrono::duration<double>(now - fps_mark).count();
      cost = {cost_sum.poll_ms / fps_frames, cost_sum.face_ms / fps_frames,
              cost_sum.ui_ms / fps_frames, cost_sum.swap_ms / fps_frames};
      fps_seconds.push_back(ui_fps);
      if (fps_seconds.size() > 10) fps_seconds.pop_front();
      cost_sum = {};
      fps_frames = 0;
      fps_mark = now;
    }
    if (!o.state_file.empty() && (now - last_state > std::chrono::milliseconds(100) || last)) {
      write_state(o.state_file, snap, panel, window, frames, cost, fps_seconds);
      last_state = now;
    }
    if (!last) build_panel();  // the next frame's, while this one is rasterised
    const auto t_swap = Clock::now();
    window.present();
    cost_sum.swap_ms += ms(t_swap, Clock::now());
    session.face_shown(audio_ns, capture::monotonic_ns());
    if (last) break;
    if (!live) window.pace();
  }
  // The window goes at once. A take being recorded is finished, and the
  // model's job stops at its next step, as the session closes.
  window.hide();
  session.snapshot(snap);
  if (!snap.job.empty())
    std::fprintf(stderr, "speechface: closing: finishing %s\n", snap.job.c_str());
  if (!snap.model_job.empty())
    std::fprintf(stderr, "speechface: closing: stopping %s\n", snap.model_job.c_str());
  return 0;
}

}  // namespace speechface::app
