// MOCHA-TIMIT electromagnetic articulography (EMA) as lip trajectories.
//
// The ASCII .ema file has one row per 2 ms sample (500 Hz): time in s, a flag,
// then 20 coil coordinates in 1/100 mm. Following MOCHA's own tools (see
// ../shared/data/README.md), 1-based columns 4/9 are the lower incisor x/y,
// 5/10 the upper lip and 6/11 the lower lip. With the nose fixed to the head
// (MOCHA's coordinates are head-corrected), the paper's parameters become
//   v2 lip opening   = (ul_y − ll_y)
//   v3 nose to chin  = −li_y   (the jaw, through the lower incisor)
//   v4 nose to lower lip = −ll_y
// in mm, each minus its mean over the first `neutral_s` seconds (the initial
// silence, MOCHA's neutral face). v1, lip width, has no coil and is absent.
#pragma once

#include <filesystem>

#include "audio/trajectory.h"

namespace speechface::audio {

struct MochaOptions {
  double neutral_s = 0.2;  // leading silence taken as the neutral face
};

// Throws naming the file and line on a malformed file.
Trajectory read_mocha_ema(const std::filesystem::path& path, const MochaOptions& options = {});

}  // namespace speechface::audio
