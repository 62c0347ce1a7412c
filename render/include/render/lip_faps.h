// The paper's lip parameters to MPEG-4 FAPs (§3.4: "FAPs were generated ...
// from the mouth articulatory parameters").
//
// With the deltas from the neutral face (mm) and the face's FAP units:
//   jaw        open_jaw (3)               = v3 / MNS   the chin drops by the nose–chin change;
//                                                        the lower lip rides on the jaw, r mm per
//                                                        mm of chin (the face's jaw geometry:
//                                                        FapDeformer::lower_lip_per_jaw(); 1 for
//                                                        files meant for other players)
//   lower lip  raise_b_midlip (5, 52)     = −(v4 − r·v3) / MNS   what the lower lip moves beyond
//   the jaw
//              raise_b_lip_lm/rm (10, 11, 57, 58) at 0.8 of it
//   upper lip  lower_t_midlip (4, 51)     = −(v2 − v4) / MNS   the opening left to the upper lip
//              lower_t_lip_lm/rm (8, 9, 55, 56) at 0.8 of it
//   corners    stretch_l/r_cornerlip (6, 7, 53, 54) = (v1 / 2) / MW   each corner half the widening
// Values are rounded to whole FAP units (14496-2 codes integers).
#pragma once

#include <array>

#include "render/fap_file.h"
#include "render/mpeg4.h"

namespace speechface::render {

FapFrame lips_to_faps(const std::array<double, 4>& lips_mm, const FapUnits& units,
                      int frame_number = 0, double lower_lip_per_jaw = 1.0);

}  // namespace speechface::render
