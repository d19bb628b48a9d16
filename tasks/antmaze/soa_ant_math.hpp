#pragma once
// 3-vectors, quaternions and rotations for the SoA ant, with MuJoCo's
// conventions: quaternions (w, x, y, z), rotation matrices row-major, a
// vector normalised to (1, 0, 0) when its norm is below 1e-15.
#include <cmath>

#include "tasks/antmaze/soa_ant_model.hpp"

namespace serene::antmaze::soa {

constexpr double kMinValue = 1e-15;  // MuJoCo's mjMINVAL

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
// Normalises in place; returns the norm before.
inline double normalize(Vec3& a) {
  const double n = norm(a);
  if (n < kMinValue) {
    a = {1, 0, 0};
  } else {
    const double inverse = 1 / n;
    a = scale(a, inverse);
  }
  return n;
}

inline Vec3 rotate(const Mat3& r, const Vec3& v) {
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}
inline Vec3 rotate_back(const Mat3& r, const Vec3& v) {  // by the transpose
  return {r[0] * v[0] + r[3] * v[1] + r[6] * v[2], r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
          r[2] * v[0] + r[5] * v[1] + r[8] * v[2]};
}
inline Vec3 column(const Mat3& r, int k) { return {r[k], r[3 + k], r[6 + k]}; }

inline Quat multiply(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
inline void normalize(Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (n < kMinValue) {
    q = {1, 0, 0, 0};
  } else {
    const double inverse = 1 / n;
    for (double& c : q) c *= inverse;
  }
}
inline Quat axis_angle(const Vec3& axis, double angle) {
  if (angle == 0) return {1, 0, 0, 0};
  const double s = std::sin(angle * 0.5);
  return {std::cos(angle * 0.5), axis[0] * s, axis[1] * s, axis[2] * s};
}
inline Mat3 to_matrix(const Quat& q) {
  const double q00 = q[0] * q[0], q01 = q[0] * q[1], q02 = q[0] * q[2], q03 = q[0] * q[3];
  const double q11 = q[1] * q[1], q12 = q[1] * q[2], q13 = q[1] * q[3];
  const double q22 = q[2] * q[2], q23 = q[2] * q[3], q33 = q[3] * q[3];
  return {q00 + q11 - q22 - q33, 2 * (q12 - q03), 2 * (q13 + q02), 2 * (q12 + q03), q00 - q11 + q22 - q33,
          2 * (q23 - q01),       2 * (q13 - q02), 2 * (q23 + q01), q00 - q11 - q22 + q33};
}

}  // namespace serene::antmaze::soa
