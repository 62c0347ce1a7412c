#include "vision/lip_parameters.h"

#include <cmath>

namespace speechface::vision {

LipParameters measure_lips(const std::vector<Vec3>& p, const LipLandmarks& m) {
  auto at = [&](int i) { return p[static_cast<size_t>(i)]; };
  return {std::abs(at(m.left_corner).x - at(m.right_corner).x),
          at(m.upper_lip).y - at(m.lower_lip).y, at(m.nose).y - at(m.chin).y,
          at(m.nose).y - at(m.lower_lip).y};
}

}  // namespace speechface::vision
