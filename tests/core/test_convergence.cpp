// Convergence orders on f = sin(2 pi x) cos(2 pi y), Wendland C2, h = 1.3 dx (docs/method.md 1).
// Prints its table: dx, RMS relative error of each operator, and the fitted order.
#include "operators/basic_operators.hpp"
#include "operators/sph2_operators.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace isph2;

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
double f(const Vec2& r) { return std::sin(two_pi * r.x()) * std::cos(two_pi * r.y()); }
Vec2 gradF(const Vec2& r) {
  return two_pi * Vec2(std::cos(two_pi * r.x()) * std::cos(two_pi * r.y()),
                       -std::sin(two_pi * r.x()) * std::sin(two_pi * r.y()));
}
double lapF(const Vec2& r) { return -2.0 * two_pi * two_pi * f(r); }

struct Errors {
  double grad_standard, grad_corrected, grad_sph2, lap_sph2, lap_morris;
};

/// RMS errors over the particles in [0.25, 0.75]^2, relative to the RMS of the exact value.
Errors measure(int n, double perturbation) {
  const double dx = 1.0 / n;
  const auto points = test::lattice(n, n, dx, perturbation, 1000 + static_cast<unsigned>(n));
  const std::vector<double> volume(points.size(), dx * dx);
  const Geometry g = buildGeometry(points, volume, makeKernel("wendland_c2", 1.3 * dx));
  const Sph2Geometry s = buildSph2Geometry(g);
  const auto phi = test::sample(points, f);
  const auto gs = gradientStandard(g, phi), gc = gradientCorrected(g, phi);
  const Sph2Derivatives d = sph2Derivatives(g, s, phi);
  const auto morris = laplacianMorris(g, phi);
  double e[5] = {}, ref_grad = 0, ref_lap = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2& r = points[i];
    if (r.minCoeff() < 0.25 || r.maxCoeff() > 0.75)
      continue;
    e[0] += (gs[i] - gradF(r)).squaredNorm();
    e[1] += (gc[i] - gradF(r)).squaredNorm();
    e[2] += (d.gradient[i] - gradF(r)).squaredNorm();
    e[3] += std::pow(d.laplacian[i] - lapF(r), 2);
    e[4] += std::pow(morris[i] - lapF(r), 2);
    ref_grad += gradF(r).squaredNorm();
    ref_lap += std::pow(lapF(r), 2);
  }
  return {std::sqrt(e[0] / ref_grad), std::sqrt(e[1] / ref_grad), std::sqrt(e[2] / ref_grad),
          std::sqrt(e[3] / ref_lap), std::sqrt(e[4] / ref_lap)};
}

/// Least-squares slope of log(error) against log(dx).
double fittedOrder(const std::vector<double>& dx, const std::vector<double>& err) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(dx.size());
  for (std::size_t k = 0; k < dx.size(); ++k) {
    const double x = std::log(dx[k]), y = std::log(err[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

struct Orders {
  double grad_standard, grad_corrected, grad_sph2, lap_sph2, lap_morris;
};

Orders convergenceTable(double perturbation) {
  std::vector<double> dx, e[5];
  std::printf("\nConvergence, f = sin(2 pi x) cos(2 pi y), Wendland C2, h = 1.3 dx, "
              "perturbation +-%.2f dx (RMS relative error on [0.25, 0.75]^2)\n",
              perturbation);
  std::printf("%10s %12s %12s %12s %12s %12s\n", "dx", "grad std", "grad corr", "grad sph2",
              "lap sph2", "lap morris");
  for (int n : {20, 40, 80, 160}) {
    const Errors r = measure(n, perturbation);
    dx.push_back(1.0 / n);
    const double v[5] = {r.grad_standard, r.grad_corrected, r.grad_sph2, r.lap_sph2,
                         r.lap_morris};
    for (int k = 0; k < 5; ++k)
      e[k].push_back(v[k]);
    std::printf("%10.5f %12.3e %12.3e %12.3e %12.3e %12.3e\n", 1.0 / n, v[0], v[1], v[2], v[3],
                v[4]);
  }
  const Orders o{fittedOrder(dx, e[0]), fittedOrder(dx, e[1]), fittedOrder(dx, e[2]),
                 fittedOrder(dx, e[3]), fittedOrder(dx, e[4])};
  std::printf("%10s %12.2f %12.2f %12.2f %12.2f %12.2f\n", "order", o.grad_standard,
              o.grad_corrected, o.grad_sph2, o.lap_sph2, o.lap_morris);
  return o;
}

} // namespace

TEST_CASE("convergence orders on particles perturbed by 0.25 dx", "[operators][convergence]") {
  const Orders o = convergenceTable(0.25);
  CHECK(o.grad_sph2 >= 1.8);
  CHECK(o.grad_corrected >= 0.9);
  CHECK(o.lap_sph2 >= 0.85);
}

TEST_CASE("convergence orders on an unperturbed lattice", "[operators][convergence]") {
  const Orders o = convergenceTable(0.0);
  CHECK(o.lap_sph2 >= 1.8);
  CHECK(o.grad_sph2 >= 1.8);
}
