#pragma once
// 3-vectors, quaternions and rotations for the SoA ant, with MuJoCo's
// conventions: quaternions (w, x, y, z), rotation matrices row-major, a
// vector normalised to (1, 0, 0) when its norm is below 1e-15.
#include <cmath>

#include "tasks/antmaze/soa_ant_model.hpp"

namespace serene::antmaze::soa {

constexpr double kMinValue = 1e-15;  // MuJoCo's mjMINVAL

// The vector helpers serve one ant (double) and kLanes ants at once (Lanes,
// soa_ant_lanes.hpp), with the same arithmetic.
template <class T>
using Vec3Of = std::array<T, 3>;
template <class T>
using QuatOf = std::array<T, 4>;
template <class T>
using Mat3Of = std::array<T, 9>;
template <class T>
struct Same {  // keeps a parameter out of template deduction
  using type = T;
};

template <class T>
inline Vec3Of<T> add(const Vec3Of<T>& a, const typename Same<Vec3Of<T>>::type& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class T>
inline Vec3Of<T> sub(const Vec3Of<T>& a, const typename Same<Vec3Of<T>>::type& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class T>
inline Vec3Of<T> scale(const Vec3Of<T>& a, const typename Same<T>::type& s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
template <class T>
inline T dot(const Vec3Of<T>& a, const typename Same<Vec3Of<T>>::type& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
inline Vec3Of<T> cross(const Vec3Of<T>& a, const typename Same<Vec3Of<T>>::type& b) {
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

template <class T>
inline Vec3Of<T> rotate(const Mat3Of<T>& r, const typename Same<Vec3Of<T>>::type& v) {
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}
template <class T>
inline Vec3Of<T> rotate_back(const Mat3Of<T>& r, const typename Same<Vec3Of<T>>::type& v) {  // by the transpose
  return {r[0] * v[0] + r[3] * v[1] + r[6] * v[2], r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
          r[2] * v[0] + r[5] * v[1] + r[8] * v[2]};
}
template <class T>
inline Vec3Of<T> column(const Mat3Of<T>& r, int k) {
  return {r[k], r[3 + k], r[6 + k]};
}

template <class T>
inline QuatOf<T> multiply(const QuatOf<T>& a, const typename Same<QuatOf<T>>::type& b) {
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
template <class T>
inline Mat3Of<T> to_matrix(const QuatOf<T>& q) {
  const T q00 = q[0] * q[0], q01 = q[0] * q[1], q02 = q[0] * q[2], q03 = q[0] * q[3];
  const T q11 = q[1] * q[1], q12 = q[1] * q[2], q13 = q[1] * q[3];
  const T q22 = q[2] * q[2], q23 = q[2] * q[3], q33 = q[3] * q[3];
  return {q00 + q11 - q22 - q33, 2 * (q12 - q03), 2 * (q13 + q02), 2 * (q12 + q03), q00 - q11 + q22 - q33,
          2 * (q23 - q01),       2 * (q13 - q02), 2 * (q23 + q01), q00 - q11 - q22 + q33};
}

}  // namespace serene::antmaze::soa
