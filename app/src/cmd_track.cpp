// speechface track TAKE [--init init.csv] [--calib calib.yml] --out CORPUS
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <memory>

#include "assets.h"
#include "audio/corpus.h"
#include "capture/take.h"
#include "commands.h"
#include "marker_fap_file.h"
#include "render/fap_file.h"
#include "vision/take_tracking.h"

namespace speechface::app {
namespace {

struct TrackArgs {
  std::string take;
  std::string init;
  std::string calib;
  std::string out;
  std::string id;
  std::string fap;
  int neutral_frames = 30;
  int search_px = 12;
};

void run_track(const TrackArgs& a) {
  const std::filesystem::path dir = a.take;
  capture::TakeReader take(dir);
  const auto init_path = !a.init.empty()                             ? std::filesystem::path(a.init)
                         : std::filesystem::exists(dir / "init.csv") ? dir / "init.csv"
                                                                     : dir / "sim_init.csv";
  if (!std::filesystem::exists(init_path)) {
    throw std::runtime_error(
        "no marker positions for the first frame: give --init (marker,camera,x_px,y_px), "
        "or place the markers in the operator panel");
  }
  const std::filesystem::path calib_path =
      !a.calib.empty() ? std::filesystem::path(a.calib)
                       : std::filesystem::path(take.info().calibration_file);
  if (calib_path.empty())
    throw std::runtime_error("no calibration: give --calib (from `speechface calibrate`)");
  const vision::MarkerSet set = vision::MarkerSet::load(asset_path("markers/mpeg4_27.csv"));
  const vision::StereoCalibration calib = vision::StereoCalibration::load(
      calib_path.is_absolute() || std::filesystem::exists(calib_path) ? calib_path
                                                                      : dir / calib_path);
  const vision::MarkerInit init = vision::read_marker_init(init_path, set);
  vision::TakeTrackingOptions o;
  o.neutral_frames = static_cast<size_t>(a.neutral_frames);
  o.tracker.search_radius_px = a.search_px;
  o.keep_markers_in_head = !a.fap.empty();
  const std::string id = a.id.empty() ? dir.filename().string() : a.id;
  const vision::TakeTrackingSummary s = vision::track_take(take, set, calib, init, o, a.out, id);
  audio::add_take_to_corpus(a.out, {id, take.info().sentence, take.info().repetition, {}, {}},
                            dir / "audio.wav");
  std::printf("%s: %zu frames tracked, %zu with v1..v4 -> %s/%s.csv (corpus %s)\n", dir.c_str(),
              s.frames, s.frames_with_lips, a.out.c_str(), id.c_str(), a.out.c_str());
  for (const auto& l : s.lost) std::printf("  %s\n", l.c_str());
  if (!a.fap.empty()) {
    render::write_fap_file(a.fap, marker_fap_sequence(set, s.markers_in_head, o.neutral_frames,
                                                      take.info().cameras.front().fps, id));
    std::printf("the markers as FAPs -> %s\n", a.fap.c_str());
  }
}

}  // namespace

void register_track(CLI::App& app) {
  auto args = std::make_shared<TrackArgs>();
  CLI::App* c = app.add_subcommand(
      "track",
      "Track the 27 markers through a take, triangulate, and add its v1..v4 to a corpus (§3.2).\n"
      "Example: speechface track takes/t1 --init t1_clicks.csv --calib calib.yml --out corpus/");
  c->add_option("take", args->take, "Take directory from `speechface record`")->required();
  c->add_option(
      "--init", args->init,
      "Marker positions on the first frame: marker,camera,x_px,y_px (default: TAKE/init.csv, "
      "or TAKE/sim_init.csv on the simulated rig)");
  c->add_option("--calib", args->calib, "Calibration file (default: the one take.json names)");
  c->add_option("--out", args->out,
                "Corpus directory: gets <take>.csv, <take>.wav, marker tracks and a takes.csv row")
      ->required();
  c->add_option("--id", args->id, "Take id in the corpus (default: the take directory's name)");
  c->add_option("--fap", args->fap,
                "Also write the 3D markers themselves as an MPEG-4 FAP file (the lips, corners "
                "and jaw as measured, in the speaker's FAP units), for `render`");
  c->add_option("--neutral-frames", args->neutral_frames,
                "First frames averaged as the neutral face (§4)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  c->add_option("--search-px", args->search_px, "Largest marker motion between frames, px")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  c->callback([args] { run_track(*args); });
}

}  // namespace speechface::app
