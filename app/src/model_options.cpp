#include "model_options.h"

#include <CLI/CLI.hpp>

namespace speechface::app {

void ModelOptions::add_to(CLI::App& c) {
  c.add_option("--features", features,
               "Acoustic features: pcbf (29 bands + F0 + energy, §3.1) "
               "or lpc (16 LPC + F0 + energy, Table 2)")
      ->check(CLI::IsMember({"pcbf", "lpc"}))
      ->capture_default_str();
  c.add_option("--context", context, "Delay-line half-width n in frames (§3.3: 5 = 83 ms)")
      ->check(CLI::Range(0, 60))
      ->capture_default_str();
  c.add_option("--step", step, "Delay-line sub-sampling (§3.3: 5, taps k-5, k, k+5)")
      ->check(CLI::Range(1, 60))
      ->capture_default_str();
  c.add_flag("--causal", causal,
             "Look only back: taps k-2n .. k (for live use without look-ahead)");
  c.add_option("--f0-window", f0_window,
               "Where the F0 window sits: trailing (the 50 ms that end with the block, no "
               "look-ahead) or centred on the block (17 ms of look-ahead)")
      ->check(CLI::IsMember({"trailing", "centred"}))
      ->capture_default_str();
  c.add_option("--k", k, "Neighbours averaged (§3.3: 1)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  c.add_option("--smooth-ms", smooth_ms, "Mean filter on predictions, ms (§4: 50; 0 = none)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  c.add_option("--index", index,
               "Nearest-neighbour search: exact, kdtree (approximate) or auto (exact up to "
               "50000 rows)")
      ->check(CLI::IsMember({"auto", "exact", "kdtree"}))
      ->capture_default_str();
  c.add_option("--checks", checks, "Leaves visited per query by the kdtree index")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
}

audio::ModelSettings ModelOptions::settings() const {
  audio::ModelSettings s;
  s.features.kind = audio::parse_feature_kind(features);
  s.context.context = context;
  s.context.step = context == 0 ? 1 : step;
  if (causal) s = audio::causal_settings(s);
  if (f0_window == "centred") {
    if (causal) {
      throw CLI::ValidationError("--f0-window",
                                 "a --causal model's F0 window ends with the block: "
                                 "leave out --f0-window centred");
    }
    s.features.pitch_window = audio::PitchWindow::kCentred;
  }
  s.k = k;
  s.smooth_ms = smooth_ms;
  s.index.kind = audio::parse_index_kind(index);
  s.index.checks = checks;
  if (context > 0 && context % step != 0) {
    throw CLI::ValidationError("--step", "--step " + std::to_string(step) +
                                             " must divide --context " + std::to_string(context));
  }
  s.check();
  return s;
}

}  // namespace speechface::app
