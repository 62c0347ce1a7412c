// speechface panel [devices]   the operator panel
// speechface demo --frames N --screenshot F.png   the panel, headless, for N frames
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "assets.h"
#include "capture/sentence_script.h"
#include "commands.h"
#include "panel_app.h"

namespace speechface::app {
namespace {

void add_device_options(CLI::App* c, PanelAppOptions& o) {
  c->add_option("--camera", o.live.cameras,
                "Cameras (default: the simulated rig, virtual:0 virtual:1)")
      ->expected(1, 2);
  c->add_flag("--sim", o.simulated_rig, "The simulated rig, whatever --camera and --mic say");
  c->add_option("--mic", o.live.microphone, "Microphone: virtual, alsa:<pcm> or none")
      ->capture_default_str();
  c->add_option("--fps", o.live.frame_rate, "Cameras' frame rate (§3: 60)")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  c->add_option("--session", o.live.session_dir,
                "Where takes, corpus and models go (default ~/speechface-session)");
  c->add_option("--speaker", o.live.speaker, "Speaker's name")->capture_default_str();
  c->add_flag("--pace-mic", o.live.pace_microphone,
              "Keep real time for an ALSA device that runs faster");
  c->add_flag("--causal", o.live.causal,
              "Live lip-sync without look-ahead (the delay line's past only): less latency");
  c->add_option("--audio-out", o.live.audio_out,
                "ALSA device the live demo plays the speech on, delayed to match the face")
      ->capture_default_str();
  c->add_option("--script", o.live.script,
                "Sentences to record, one a line, '#' for comments (default: the paper's five "
                "TIMIT sentences, Table 1); the simulated speaker says them too")
      ->check(CLI::ExistingFile);
  c->add_option("--repetitions", o.live.repetitions,
                "Takes of each sentence, in random order (§4: 5)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  c->add_option("--sim-sway", o.live.sim_sway,
                "How far the simulated speaker's head moves about: 1 a gentle sway, 0 still, "
                "more a restless speaker (to practise placing markers on held pictures, H)")
      ->check(CLI::Range(0.0, 20.0))
      ->capture_default_str();
  c->add_option("--state", o.state_file,
                "Write the panel's state as JSON here, ten times a second");
  c->add_option("--size", o.width, "Window width")->check(CLI::Range(800, 7680));
  c->add_flag(
      "--present", o.present,
      "Start with the face alone, filling the window, for an audience (F or Esc: the panel)");
  c->add_flag("--fullscreen", o.fullscreen, "Start filling the screen (F11: a window again)");
}

// What the options mean together.
void settle(PanelAppOptions& o, const std::filesystem::path& default_session) {
  if (o.simulated_rig) {
    o.live.cameras = {"virtual:0", "virtual:1"};
    o.live.microphone = "virtual";
  }
  if (o.live.session_dir.empty()) o.live.session_dir = default_session;
  // A script that holds no sentence is refused before any window opens.
  if (!o.live.script.empty()) capture::read_sentence_script(o.live.script);
  o.height = o.width * 9 / 16;
}

}  // namespace

void register_panel(CLI::App& app) {
  auto o = std::make_shared<PanelAppOptions>();
  CLI::App* c = app.add_subcommand("panel",
                                   "The operator panel: devices, cameras and markers, recording, "
                                   "calibration, model, live lip-sync, face.\n"
                                   "Example: speechface panel --camera aravis:192.168.1.20 "
                                   "--camera aravis:192.168.1.21 --mic alsa:default");
  add_device_options(c, *o);
  c->add_flag(
      "--no-sim-markers", [o](int64_t) { o->live.place_markers_from_simulation = false; },
      "On the simulated rig, leave the markers for the operator to click");
  c->callback([o] {
    settle(*o, default_session_dir());
    if (const int r = run_panel(*o)) std::exit(r);
  });

  auto d = std::make_shared<PanelAppOptions>();
  d->frames = 300;
  CLI::App* demo =
      app.add_subcommand("demo",
                         "The panel on the simulated rig for a number of frames, then a screenshot "
                         "(headless: under xvfb-run).\n"
                         "Example: speechface demo --frames 300 --screenshot panel.png");
  add_device_options(demo, *d);
  demo->add_option("--frames", d->frames, "Frames to run")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  demo->add_option("--screenshot", d->screenshot, "PNG of the last frame");
  demo->add_flag(
      "--no-sim-markers", [d](int64_t) { d->live.place_markers_from_simulation = false; },
      "Leave the markers for clicking");
  demo->callback([d] {
    settle(*d, std::filesystem::temp_directory_path() / "speechface-demo-session");
    d->wait_for_model = true;
    if (const int r = run_panel(*d)) std::exit(r);
  });
}

}  // namespace speechface::app
