#pragma once
// A double for each of kLanes ants, for the SoA ant's kinematics and smooth
// dynamics (docs/tasks/antmaze.md, "Speed"): every operation is a plain loop
// over the lanes, which the compiler turns into vector instructions, and does
// in each lane exactly what the scalar operation does (the same roundings:
// an ant's numbers do not depend on the ants beside it). Branches on values
// are selects, each lane taking its own side.
#include <cmath>

namespace serene::antmaze::soa {

constexpr int kLanes = 4;

struct Lanes {
  double v[kLanes];
  Lanes() = default;
  Lanes(double s) {  // NOLINT: a model constant meets the lanes as the same value in each
    for (int l = 0; l < kLanes; ++l) v[l] = s;
  }
  double& operator[](int l) { return v[l]; }
  double operator[](int l) const { return v[l]; }
};

template <class F>
inline Lanes each_lane(const F& f) {
  Lanes r;
  for (int l = 0; l < kLanes; ++l) r.v[l] = f(l);
  return r;
}

inline Lanes operator+(const Lanes& a, const Lanes& b) { return each_lane([&](int l) { return a.v[l] + b.v[l]; }); }
inline Lanes operator-(const Lanes& a, const Lanes& b) { return each_lane([&](int l) { return a.v[l] - b.v[l]; }); }
inline Lanes operator*(const Lanes& a, const Lanes& b) { return each_lane([&](int l) { return a.v[l] * b.v[l]; }); }
inline Lanes operator/(const Lanes& a, const Lanes& b) { return each_lane([&](int l) { return a.v[l] / b.v[l]; }); }
inline Lanes operator-(const Lanes& a) { return each_lane([&](int l) { return -a.v[l]; }); }
inline Lanes& operator+=(Lanes& a, const Lanes& b) { return a = a + b; }
inline Lanes& operator-=(Lanes& a, const Lanes& b) { return a = a - b; }
inline Lanes& operator*=(Lanes& a, const Lanes& b) { return a = a * b; }
inline Lanes& operator/=(Lanes& a, const Lanes& b) { return a = a / b; }

inline Lanes sqrt(const Lanes& a) { return each_lane([&](int l) { return std::sqrt(a.v[l]); }); }
// where(a < b, x, y): x in the lanes where a < b, y in the others.
inline Lanes where_less(const Lanes& a, const Lanes& b, const Lanes& x, const Lanes& y) {
  return each_lane([&](int l) { return a.v[l] < b.v[l] ? x.v[l] : y.v[l]; });
}
inline Lanes where_equal(const Lanes& a, const Lanes& b, const Lanes& x, const Lanes& y) {
  return each_lane([&](int l) { return a.v[l] == b.v[l] ? x.v[l] : y.v[l]; });
}

}  // namespace serene::antmaze::soa
