#include "render/marker_faps.h"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace speechface::render {

FapUnits fapu_from_markers(const MarkerDisplacements& p) {
  const auto at = [&](const char* fdp) {
    const auto it = p.find(fdp);
    if (it == p.end())
      throw std::invalid_argument(std::string("FAP units need the neutral position of marker ") +
                                  fdp);
    return it->second;
  };
  FapUnits u;
  const double mouth_y = 0.5 * (at("8.1")[1] + at("8.2")[1]);
  u.mns = std::abs(at("9.15")[1] - mouth_y) / 1024.0;
  const auto l = at("8.3"), r = at("8.4");
  u.mw = std::hypot(l[0] - r[0], l[1] - r[1], l[2] - r[2]) / 1024.0;
  if (!(u.mns > 0) || !(u.mw > 0))
    throw std::invalid_argument("FAP units: the neutral mouth has no size");
  return u;
}

FapFrame markers_to_faps(const MarkerDisplacements& d, const FapUnits& u, int frame_number,
                         double lower_lip_per_jaw) {
  FapFrame f;
  f.number = frame_number;
  const auto chin = d.find("2.10");
  const double jaw_dy = chin == d.end() ? 0.0 : chin->second[1];
  const auto value = [&](int n) -> std::optional<int> {
    const FapDefinition& def = fap(n);
    const auto it = d.find(def.fp);
    if (it == d.end()) return std::nullopt;
    const int axis = def.axis == Axis::kX ? 0 : def.axis == Axis::kY ? 1 : 2;
    double mm = it->second[static_cast<size_t>(axis)];
    if (n == 52 || n == 57 || n == 58) mm -= lower_lip_per_jaw * jaw_dy;  // beyond the jaw
    return static_cast<int>(std::lround(def.sign * mm / u.of(def.unit)));
  };
  if (chin != d.end()) f.set(3, static_cast<int>(std::lround(-jaw_dy / u.mns)));
  for (int n = 51; n <= 60; ++n) {
    if (const auto v = value(n)) {
      f.set(n, *v);
      f.set(n - 47, *v);  // the inner lip's FAP (4..13) follows the outer one
    }
  }
  return f;
}

}  // namespace speechface::render
