// How the markers move when the lip parameters change: the face model of the
// virtual rig, and the inverse of lip_parameters.h (measuring displaced markers
// gives back the neutral measurement plus the deltas exactly).
//
// Given deltas d = (dv1..dv4) from the neutral face, in the head frame:
//   jaw and chin (2.10..2.14) move down by dv3 (2.13/2.14 at the jaw angle by
//     half of it); the lower lip centre 8.2 moves down by dv4 and 8.7/8.8 by
//     0.8·dv4; the upper lip centre 8.1 moves up by dv2 − dv4 and 8.5/8.6 by
//     0.8·(dv2 − dv4); the corners 8.3/8.4 move out by dv1/2 each, 8.5..8.8
//     by dv1/4; the cheeks beside the mouth follow the corners by a half and
//     the jaw by a third. Nose and rigid markers do not move.
#pragma once

#include <vector>

#include "vision/geometry.h"
#include "vision/lip_parameters.h"
#include "vision/marker_set.h"

namespace speechface::vision {

std::vector<Vec3> markers_for_lips(const MarkerSet& set, const LipParameters& deltas_mm);

}  // namespace speechface::vision
