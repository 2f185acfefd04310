// Kernel normalisation and derivative consistency, for every kernel.
#include "kernels/kernels.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

using namespace isph2;

namespace {

/// sum_j W(x - x_j) V_j and sum_j grad W V_j over a unit lattice (V = 1) at a point x.
void latticeSums(const Kernel& kernel, const Vec2& x, double& sum_w, Vec2& sum_grad) {
  sum_w = 0.0;
  sum_grad = Vec2::Zero();
  std::visit(
      [&](const auto& k) {
        for (int i = -15; i <= 15; ++i)
          for (int j = -15; j <= 15; ++j) {
            const Vec2 d = x - Vec2(i, j);
            const double r = d.norm();
            sum_w += k.w(r);
            if (r > 0.0)
              sum_grad += k.dwdr(r) / r * d;
          }
      },
      kernel);
}

const char* const kernel_names[] = {"wendland_c2", "cubic_spline", "quintic_spline"};

} // namespace

TEST_CASE("kernels integrate to one over the plane", "[kernels]") {
  for (const std::string name : kernel_names) {
    const Kernel kernel = makeKernel(name, 0.7);
    const double support = kernelSupport(kernel);
    // Composite Simpson rule for the integral of 2 pi r w(r) dr over [0, support].
    const int m = 20000;
    const double step = support / m;
    double integral = 0.0;
    std::visit(
        [&](const auto& k) {
          for (int s = 0; s <= m; ++s) {
            const double r = s * step;
            const double weight = (s == 0 || s == m) ? 1.0 : (s % 2 ? 4.0 : 2.0);
            integral += weight * 2.0 * std::numbers::pi * r * k.w(r);
          }
        },
        kernel);
    integral *= step / 3.0;
    INFO(name);
    CHECK(integral == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("lattice sums: sum W V = 1 and sum grad W V = 0 within 1e-3", "[kernels]") {
  // Lattice sums converge to the integral as h/dx grows. At the default h/dx = 1.3 the
  // Wendland C2 sum is 1.0105 at lattice points: the table shows it. The 1e-3
  // bound is asserted at h/dx = 2.5, where every kernel is resolved by the lattice.
  std::printf("\nLattice sums at lattice points (V = dx^2):\n%16s %6s %14s %16s\n", "kernel",
              "h/dx", "sum W V - 1", "|sum grad W V| h");
  for (const std::string name : kernel_names)
    for (double h_over_dx : {1.3, 2.0, 2.5}) {
      const Kernel kernel = makeKernel(name, h_over_dx);
      double sum_w = 0.0;
      Vec2 sum_grad;
      latticeSums(kernel, Vec2::Zero(), sum_w, sum_grad);
      std::printf("%16s %6.1f %14.2e %16.2e\n", name.c_str(), h_over_dx, sum_w - 1.0,
                  sum_grad.norm() * h_over_dx);
      if (h_over_dx == 2.5) {
        INFO(name << " h/dx = " << h_over_dx);
        CHECK(std::abs(sum_w - 1.0) <= 1e-3);
        CHECK(sum_grad.norm() * h_over_dx <= 1e-3);
      }
    }
  // Off the lattice points the partition of unity still holds to 1e-3 at h/dx = 2.5.
  for (const std::string name : kernel_names)
    for (const Vec2& x : {Vec2(0.3, 0.13), Vec2(0.5, 0.5), Vec2(0.1, 0.45)}) {
      double sum_w = 0.0;
      Vec2 sum_grad;
      latticeSums(makeKernel(name, 2.5), x, sum_w, sum_grad);
      INFO(name << " at (" << x.x() << ", " << x.y() << ")");
      CHECK(std::abs(sum_w - 1.0) <= 1e-3);
    }
}

TEST_CASE("kernel derivatives match finite differences and vanish at the support", "[kernels]") {
  for (const std::string name : {"wendland_c2", "cubic_spline", "quintic_spline"}) {
    const Kernel kernel = makeKernel(name, 0.5);
    const double support = kernelSupport(kernel);
    std::visit(
        [&](const auto& k) {
          for (double r = 0.01; r < support; r += 0.037) {
            const double e = 1e-6;
            const double fd = (k.w(r + e) - k.w(r - e)) / (2 * e);
            INFO(name << " r = " << r);
            CHECK(k.dwdr(r) == Approx(fd).epsilon(1e-6).margin(1e-8));
            CHECK(k.dwdr(r) <= 0.0);
          }
          CHECK(k.w(support) == 0.0);
          CHECK(k.dwdr(support) == 0.0);
          CHECK(k.w(0.0) > k.w(0.1));
        },
        kernel);
  }
}

TEST_CASE("unknown kernels and bad smoothing lengths are rejected with their value",
          "[kernels]") {
  CHECK_THROWS_WITH(makeKernel("gaussian", 1.0), Catch::Contains("gaussian"));
  CHECK_THROWS_WITH(makeKernel("wendland_c2", 0.0), Catch::Contains("smoothing length"));
  CHECK_THROWS(makeKernel("wendland_c2", std::nan("")));
}

#if defined(__SSE2__)
TEST_CASE("the Wendland C2 kernel two distances at a time gives the scalar w and dw/dr bit "
          "for bit",
          "[kernels]") {
  const WendlandC2 kernel(0.013);
  std::vector<double> r = {0.0, 1e-300, 0.026, 0.0260000001, 0.03, 1.0};
  for (int k = 1; k < 2000; ++k) // the support and a little beyond, irregularly
    r.push_back(0.0275 * k / 2000.0 + 1e-7 * std::sin(k));
  if (r.size() % 2)
    r.push_back(0.001);
  for (std::size_t k = 0; k < r.size(); k += 2) {
    __m128d w, dwdr;
    kernel.wAndSlope2(_mm_set_pd(r[k + 1], r[k]), w, dwdr);
    double wv[2], dv[2];
    _mm_storeu_pd(wv, w);
    _mm_storeu_pd(dv, dwdr);
    for (int lane = 0; lane < 2; ++lane) {
      INFO("r = " << r[k + lane]);
      // Compared as bits: -0.0 == 0.0 would hide a sign.
      CHECK(std::signbit(wv[lane]) == std::signbit(kernel.w(r[k + lane])));
      CHECK(wv[lane] == kernel.w(r[k + lane]));
      CHECK(std::signbit(dv[lane]) == std::signbit(kernel.dwdr(r[k + lane])));
      CHECK(dv[lane] == kernel.dwdr(r[k + lane]));
    }
  }
}
#endif
