#include "render/lip_faps.h"

#include <cmath>

namespace speechface::render {

FapFrame lips_to_faps(const std::array<double, 4>& v, const FapUnits& u, int frame_number,
                      double ratio) {
  FapFrame f;
  f.number = frame_number;
  auto units = [](double mm, double unit) { return static_cast<int>(std::lround(mm / unit)); };
  const double jaw = v[2];
  const double lower_beyond_jaw = v[3] - ratio * v[2];
  const double upper = v[1] - v[3];
  const double corner = v[0] / 2;
  f.set(3, units(jaw, u.mns));
  for (int n : {5, 52}) f.set(n, units(-lower_beyond_jaw, u.mns));
  for (int n : {10, 11, 57, 58}) f.set(n, units(-0.8 * lower_beyond_jaw, u.mns));
  for (int n : {4, 51}) f.set(n, units(-upper, u.mns));
  for (int n : {8, 9, 55, 56}) f.set(n, units(-0.8 * upper, u.mns));
  for (int n : {6, 7, 53, 54}) f.set(n, units(corner, u.mw));
  return f;
}

}  // namespace speechface::render
