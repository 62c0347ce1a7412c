// Small geometry value types for vision's public interface (OpenCV stays
// inside the module). Names carry frames: point_in_left_cam, right_from_left.
#pragma once

#include <cmath>

namespace speechface::vision {

struct Vec2 {
  double x = 0, y = 0;
};

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  double dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
  Vec3 cross(const Vec3& o) const {
    return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x};
  }
  double norm() const { return std::sqrt(dot(*this)); }
};

struct Mat3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 operator*(const Vec3& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  Mat3 operator*(const Mat3& o) const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        r.m[i][j] = 0;
        for (int k = 0; k < 3; ++k) r.m[i][j] += m[i][k] * o.m[k][j];
      }
    return r;
  }
  Mat3 transposed() const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m[j][i];
    return r;
  }
  // Rotation by Rodrigues vector (axis × angle, radians).
  static Mat3 rotation(const Vec3& axis_angle);
};

// A rigid transform b_from_a: p_b = R p_a + t.
struct Rigid3 {
  Mat3 R;
  Vec3 t;
  Vec3 operator*(const Vec3& p) const { return R * p + t; }
  Rigid3 operator*(const Rigid3& o) const { return {R * o.R, R * o.t + t}; }
  Rigid3 inverse() const {
    const Mat3 rt = R.transposed();
    return {rt, (rt * t) * -1.0};
  }
};

inline Mat3 Mat3::rotation(const Vec3& w) {
  const double a = w.norm();
  Mat3 r;
  if (a < 1e-15) return r;
  const Vec3 k = w * (1.0 / a);
  const double c = std::cos(a), s = std::sin(a), v = 1 - c;
  r.m[0][0] = k.x * k.x * v + c;
  r.m[0][1] = k.x * k.y * v - k.z * s;
  r.m[0][2] = k.x * k.z * v + k.y * s;
  r.m[1][0] = k.y * k.x * v + k.z * s;
  r.m[1][1] = k.y * k.y * v + c;
  r.m[1][2] = k.y * k.z * v - k.x * s;
  r.m[2][0] = k.z * k.x * v - k.y * s;
  r.m[2][1] = k.z * k.y * v + k.x * s;
  r.m[2][2] = k.z * k.z * v + c;
  return r;
}

}  // namespace speechface::vision
