#include "vision/face_kinematics.h"

namespace speechface::vision {

std::vector<Vec3> markers_for_lips(const MarkerSet& set, const LipParameters& d) {
  std::vector<Vec3> p;
  for (const auto& m : set.markers()) p.push_back(m.neutral_in_head_mm);
  auto move = [&](const char* fdp, double dx, double dy) {
    Vec3& v = p[static_cast<size_t>(set.index_of(fdp))];
    v.x += dx;
    v.y += dy;
  };
  const double jaw = d[2], lower = d[3], upper = d[1] - d[3], half_width = d[0] / 2;
  for (const char* f : {"2.10", "2.11", "2.12"}) move(f, 0, -jaw);
  move("2.13", 0, -0.5 * jaw);
  move("2.14", 0, -0.5 * jaw);
  move("8.2", 0, -lower);
  move("8.7", half_width / 2, -0.8 * lower);
  move("8.8", -half_width / 2, -0.8 * lower);
  move("8.1", 0, upper);
  move("8.5", half_width / 2, 0.8 * upper);
  move("8.6", -half_width / 2, 0.8 * upper);
  move("8.3", half_width, 0);
  move("8.4", -half_width, 0);
  move("5.3", 0.5 * half_width, -jaw / 3);
  move("5.4", -0.5 * half_width, -jaw / 3);
  return p;
}

}  // namespace speechface::vision
