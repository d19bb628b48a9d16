#pragma once
// Which exp, sin and cos a run's controller and physics use (--math): the C
// library's, as docs/spec.md §1 fixes them (exact, the default), or the
// project's own inline ones (fast: engine/fast_math.hpp), which give other
// results. Code that calls them is a template on one of the two policies
// below, instantiated for both and chosen once a controller or step call, so
// that the exact path is the code it always was.
#include <cmath>

#include "engine/fast_math.hpp"
#include "engine/named_values.hpp"

namespace serene {

enum class MathMode { exact, fast };

inline const NamedValues<MathMode> kMathModes{{"exact", MathMode::exact}, {"fast", MathMode::fast}};

struct ExactMath {
  static double exp(double x) { return std::exp(x); }
  // The compiler makes one sincos call of the two.
  static void sincos(double x, double& sine, double& cosine) {
    sine = std::sin(x);
    cosine = std::cos(x);
  }
  static void sincos(float x, float& sine, float& cosine) {
    sine = std::sin(x);
    cosine = std::cos(x);
  }
};

struct FastMath {
  static double exp(double x) { return fast_math::exp(x); }
  static void sincos(double x, double& sine, double& cosine) { fast_math::sincos(x, sine, cosine); }
  // The C library's float sinf and cosf: cheaper than ours in double on
  // HardMaze's lasers, whose walks wait on them (bench/README.md).
  static void sincos(float x, float& sine, float& cosine) { ExactMath::sincos(x, sine, cosine); }
};

}  // namespace serene
