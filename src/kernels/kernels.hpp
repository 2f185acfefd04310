// SPH kernels in 2D, normalised so that the integral over the plane is 1.
// Value types with no global state: w(r), dwdr(r), support(). The smoothing length h is
// fixed at construction; q = r / h.
#pragma once

#include <numbers>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <string>
#include <string_view>
#include <variant>

namespace isph2 {

/// Wendland C2 (Wendland 1995, 2D normalisation of Dehnen & Aly 2012), support 2h.
class WendlandC2 {
public:
  explicit WendlandC2(double h) : h_(h), alpha_(7.0 / (4.0 * std::numbers::pi * h * h)) {}
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double w(double r) const {
    const double q = r / h_;
    if (q >= 2.0)
      return 0.0;
    const double a = 1.0 - 0.5 * q;
    const double a2 = a * a;
    return alpha_ * a2 * a2 * (2.0 * q + 1.0);
  }
  /// dw/dr = alpha * (-5 q (1 - q/2)^3) / h.
  double dwdr(double r) const {
    const double q = r / h_;
    if (q >= 2.0)
      return 0.0;
    const double a = 1.0 - 0.5 * q;
    return alpha_ * (-5.0 * q * a * a * a) / h_;
  }
#if defined(__SSE2__)
  /// w and dw/dr of two distances at once (SSE2, x86-64's baseline): the operations of w()
  /// and dwdr() in their order, two lanes of a packed division rounding as two scalar ones,
  /// so the same bits (tests/core/test_kernels.cpp checks it; a build that contracts
  /// multiply-adds differently in the two could break that and the test says so). Geometry
  /// evaluates every pair with it: one pair at a time the three dependent divisions per pair
  /// left the loop waiting on the divider.
  void wAndSlope2(__m128d r, __m128d& w, __m128d& dwdr) const {
    const __m128d one = _mm_set1_pd(1.0), two = _mm_set1_pd(2.0);
    const __m128d q = _mm_div_pd(r, _mm_set1_pd(h_));
    const __m128d inside = _mm_cmpnge_pd(q, two); // !(q >= 2), true for NaN as the scalar
    const __m128d a = _mm_sub_pd(one, _mm_mul_pd(_mm_set1_pd(0.5), q));
    const __m128d a2 = _mm_mul_pd(a, a);
    const __m128d alpha = _mm_set1_pd(alpha_);
    w = _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(alpha, a2), a2), _mm_add_pd(_mm_mul_pd(two, q), one));
    w = _mm_and_pd(inside, w);
    const __m128d s = _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(_mm_mul_pd(_mm_set1_pd(-5.0), q), a), a), a);
    dwdr = _mm_and_pd(inside, _mm_div_pd(_mm_mul_pd(alpha, s), _mm_set1_pd(h_)));
  }
#endif

private:
  double h_;
  double alpha_;
};

/// Cubic B-spline (Monaghan & Lattanzio 1985), support 2h.
class CubicSpline {
public:
  explicit CubicSpline(double h) : h_(h), alpha_(10.0 / (7.0 * std::numbers::pi * h * h)) {}
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double w(double r) const {
    const double q = r / h_;
    if (q >= 2.0)
      return 0.0;
    if (q >= 1.0) {
      const double a = 2.0 - q;
      return alpha_ * 0.25 * a * a * a;
    }
    return alpha_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  }
  double dwdr(double r) const {
    const double q = r / h_;
    if (q >= 2.0)
      return 0.0;
    if (q >= 1.0) {
      const double a = 2.0 - q;
      return alpha_ * (-0.75 * a * a) / h_;
    }
    return alpha_ * (-3.0 * q + 2.25 * q * q) / h_;
  }

private:
  double h_;
  double alpha_;
};

/// Quintic spline (Morris 1996), support 3h.
class QuinticSpline {
public:
  explicit QuinticSpline(double h) : h_(h), alpha_(7.0 / (478.0 * std::numbers::pi * h * h)) {}
  double h() const { return h_; }
  double support() const { return 3.0 * h_; }
  double w(double r) const {
    const double q = r / h_;
    if (q >= 3.0)
      return 0.0;
    double s = pow5(3.0 - q);
    if (q < 2.0)
      s -= 6.0 * pow5(2.0 - q);
    if (q < 1.0)
      s += 15.0 * pow5(1.0 - q);
    return alpha_ * s;
  }
  double dwdr(double r) const {
    const double q = r / h_;
    if (q >= 3.0)
      return 0.0;
    double s = -5.0 * pow4(3.0 - q);
    if (q < 2.0)
      s += 30.0 * pow4(2.0 - q);
    if (q < 1.0)
      s -= 75.0 * pow4(1.0 - q);
    return alpha_ * s / h_;
  }

private:
  static double pow4(double a) { return (a * a) * (a * a); }
  static double pow5(double a) { return pow4(a) * a; }
  double h_;
  double alpha_;
};

/// A kernel chosen at run time; hot loops std::visit it once, outside the loop.
using Kernel = std::variant<WendlandC2, CubicSpline, QuinticSpline>;

/// Names accepted by makeKernel: "wendland_c2", "cubic_spline", "quintic_spline".
Kernel makeKernel(std::string_view name, double h);
/// The name of the kernel held by a variant.
std::string kernelName(const Kernel& kernel);
/// Support radius of the kernel held by a variant.
double kernelSupport(const Kernel& kernel);

} // namespace isph2
