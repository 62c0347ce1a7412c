// The 3D markers themselves to MPEG-4 FAPs: the paper's debugging path (§3.4
// drove the face with the measured markers before the predicted v̂), and a
// direct measure of what the face would do with perfect prediction.
//
// Input: each marker's displacement from the neutral face, in the head frame
// (x towards the face's left, y up, z out of the face: the MPEG-4 axes), mm,
// by feature point. Each FAP whose feature point carries a marker is its
// displacement along the FAP's axis, signed as the FAP is, in its unit:
//   outer lips  51–60 from 8.1–8.8 (the lower-lip ones, 52, 57, 58, relative to
//               the jaw: what the lip moves beyond r mm per mm of chin drop)
//   jaw         open_jaw (3) from the chin marker 2.10 (MPEG-4 moves 2.1, the
//               chin's bottom; no marker sits there)
//   inner lips  4–13 copy their outer counterparts (51–60): inner lip points
//               cannot carry markers
// Markers without a displacement leave their FAPs unset. Values are rounded to
// whole FAP units.
#pragma once

#include <array>
#include <map>
#include <string>

#include "render/fap_file.h"
#include "render/mpeg4.h"

namespace speechface::render {

using MarkerDisplacements = std::map<std::string, std::array<double, 3>>;  // fdp → (x, y, z) mm

// The FAP units of a speaker's neutral face from its markers (positions, head
// frame, mm): MNS from the nose bottom (9.15) to the mouth middle (between 8.1
// and 8.2), MW from corner to corner (8.3–8.4), each / 1024. Throws naming a
// missing marker.
FapUnits fapu_from_markers(const MarkerDisplacements& neutral_positions);

FapFrame markers_to_faps(const MarkerDisplacements& displacement_mm, const FapUnits& units,
                         int frame_number = 0, double lower_lip_per_jaw = 1.0);

}  // namespace speechface::render
