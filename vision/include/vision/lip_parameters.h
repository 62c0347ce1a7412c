// The four articulatory lip parameters of §3.2, from markers in the head frame
// (head_pose.h), in mm:
//   v1 horizontal distance between the lip corners (8.3, 8.4), along x
//   v2 vertical distance between the lips (8.1, 8.2), along y
//   v3 vertical distance from the nose (9.3) to the chin (2.10)
//   v4 vertical distance from the nose (9.3) to the lower lip (8.2)
// "Minus the neutral face" (§4) is the caller's subtraction of a neutral
// measurement (neutral_lips()).
#pragma once

#include <array>
#include <vector>

#include "vision/geometry.h"
#include "vision/marker_set.h"

namespace speechface::vision {

using LipParameters = std::array<double, 4>;  // v1..v4, mm

LipParameters measure_lips(const std::vector<Vec3>& markers_in_head, const LipLandmarks& marks);

}  // namespace speechface::vision
