// A tracked take's 3D markers as an MPEG-4 FAP file (render/marker_faps.h):
// the paper's debugging path, the face driven by what the markers did.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/fap_file.h"
#include "vision/geometry.h"
#include "vision/marker_set.h"

namespace speechface::app {

// `frames`: per video frame, each marker in the head frame (mm) or nothing.
// The neutral face is the mean of each marker over the first `neutral_frames`
// frames that have it (§4); the FAP units are the speaker's, from it. Throws
// when the neutral face lacks a marker the units need.
render::FapSequence marker_fap_sequence(
    const vision::MarkerSet& set,
    const std::vector<std::vector<std::optional<vision::Vec3>>>& frames, size_t neutral_frames,
    double fps, const std::string& name);

}  // namespace speechface::app
