// speechface calibrate --left 'GLOB' --right 'GLOB' --board 9x6 --square S --out calib.yml [--json
// OUT] speechface calibrate --virtual --out calib.yml
#include <CLI/CLI.hpp>

#include <fnmatch.h>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "assets.h"
#include "commands.h"
#include "vision/stereo_calibration.h"
#include "vision/virtual_rig.h"

namespace speechface::app {
namespace {

struct CalibrateArgs {
  std::string left, right, board = "9x6", out, json;
  double square = 1.0;
  bool virtual_rig = false;
  bool tangential = false;
};

std::vector<std::filesystem::path> expand(const std::string& pattern) {
  const std::filesystem::path p(pattern);
  const auto dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::vector<std::filesystem::path> out;
  if (std::filesystem::is_directory(dir)) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (fnmatch(p.filename().c_str(), e.path().filename().c_str(), 0) == 0)
        out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  if (out.empty())
    throw std::runtime_error("no image matches '" + pattern + "' (quote the pattern)");
  return out;
}

void run_calibrate(const CalibrateArgs& a) {
  vision::StereoCalibration c;
  std::vector<std::string> rejected;
  if (a.virtual_rig) {
    c = vision::VirtualRig(vision::MarkerSet::load(asset_path("markers/mpeg4_27.csv")))
            .calibration();
    std::printf("the simulated rig's own cameras (exact)\n");
  } else {
    if (a.left.empty() || a.right.empty())
      throw std::runtime_error("give --left and --right image patterns, or --virtual");
    vision::ChessboardOptions o;
    if (std::sscanf(a.board.c_str(), "%dx%d", &o.inner_cols, &o.inner_rows) != 2) {
      throw CLI::ValidationError("--board", "--board must be COLSxROWS inner corners, e.g. 9x6");
    }
    o.square_mm = a.square;
    o.model.tangential = a.tangential;
    const vision::ChessboardReport r =
        vision::calibrate_from_chessboards(expand(a.left), expand(a.right), o);
    c = r.calibration;
    rejected = r.rejected;
    for (const auto& why : rejected) std::printf("  skipped %s\n", why.c_str());
  }
  c.save(a.out);
  std::printf("%d pairs: RMS reprojection %.4f px, mean epipolar %.4f px, baseline %.2f -> %s\n",
              c.pairs_used, c.rms_px, c.epipolar_px, c.right_from_left.t.norm(), a.out.c_str());
  if (!a.json.empty()) {
    std::ofstream(a.json) << nlohmann::json{{"pairs_used", c.pairs_used},
                                            {"rms_px", c.rms_px},
                                            {"epipolar_px", c.epipolar_px},
                                            {"rejected", rejected}}
                                 .dump(2)
                          << '\n';
  }
}

}  // namespace

void register_calibrate(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* c =
      app.add_subcommand("calibrate",
                         "Stereo calibration with radial distortion from chessboard pairs (§3.2).\n"
                         "Example: speechface calibrate --left 'boards/left*.jpg' --right "
                         "'boards/right*.jpg' --board 9x6 "
                         "--square 25 --out calib.yml --json calib.json");
  c->add_option("--left", args->left, "Left images (a quoted pattern)");
  c->add_option("--right", args->right, "Right images, paired with the left ones in sorted order");
  c->add_option("--board", args->board, "Inner corners, COLSxROWS")->capture_default_str();
  c->add_option("--square", args->square, "Square size (mm); sets the units of the result")
      ->capture_default_str();
  c->add_flag("--tangential", args->tangential, "Also estimate tangential distortion");
  c->add_flag("--virtual", args->virtual_rig,
              "Write the simulated rig's exact calibration instead");
  c->add_option("--out", args->out, "Calibration file to write (YAML)")->required();
  c->add_option("--json", args->json, "Also write {pairs_used, rms_px, epipolar_px} as JSON");
  c->callback([args] { run_calibrate(*args); });
}

}  // namespace speechface::app
