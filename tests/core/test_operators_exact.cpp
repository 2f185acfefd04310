// Exactness of the corrected and SPH(2) operators on disordered particles (docs/method.md 1).
#include "operators/basic_operators.hpp"
#include "operators/sph2_operators.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace isph2;

namespace {

struct Setup {
  std::vector<Vec2> points;
  std::vector<double> volume;
  Geometry geometry;
  std::vector<std::size_t> interior; ///< particles whose whole support is inside the patch
};

Setup perturbedPatch(double perturbation) {
  const double dx = 0.02;
  const int n = 30;
  Setup s;
  s.points = test::lattice(n, n, dx, perturbation);
  s.volume.assign(s.points.size(), dx * dx);
  s.geometry = buildGeometry(s.points, s.volume, makeKernel("wendland_c2", 1.3 * dx));
  const double margin = 2.6 * dx + dx;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Vec2& r = s.points[i];
    if (r.minCoeff() > margin && r.maxCoeff() < n * dx - margin)
      s.interior.push_back(i);
  }
  return s;
}

double relative(double got, double want) { return std::abs(got - want) / std::abs(want); }
double relative(const Vec2& got, const Vec2& want) { return (got - want).norm() / want.norm(); }

} // namespace

TEST_CASE("corrected gradient is exact for linear fields on particles perturbed by 0.4 dx",
          "[operators][exact]") {
  const Setup s = perturbedPatch(0.4);
  const auto phi = test::sample(s.points, [](const Vec2& r) { return 1.5 - 2 * r.x() + 7 * r.y(); });
  const auto grad = gradientCorrected(s.geometry, phi);
  double worst = 0.0;
  for (std::size_t i : s.interior)
    worst = std::max(worst, relative(grad[i], Vec2(-2, 7)));
  INFO("worst relative error " << worst << " over " << s.interior.size() << " particles");
  CHECK(worst <= 1e-8);
  CHECK(s.geometry.L_fallback_count == 0);
}

TEST_CASE("SPH(2) gradient, Hessian and Laplacian are exact for quadratics on particles "
          "perturbed by 0.4 dx",
          "[operators][exact]") {
  const Setup s = perturbedPatch(0.4);
  const test::Quadratic f;
  const auto phi = test::sample(s.points, f);
  const Sph2Geometry s2 = buildSph2Geometry(s.geometry);
  const Sph2Derivatives d = sph2Derivatives(s.geometry, s2, phi);
  double worst_grad = 0, worst_hess = 0, worst_lap = 0;
  const Eigen::Vector3d exact_hessian(f.hxx, f.hyy, f.hxy);
  for (std::size_t i : s.interior) {
    worst_grad = std::max(worst_grad, relative(d.gradient[i], f.gradient(s.points[i])));
    worst_hess = std::max(worst_hess, (d.hessian[i] - exact_hessian).norm() / exact_hessian.norm());
    worst_lap = std::max(worst_lap, relative(d.laplacian[i], f.laplacian()));
  }
  INFO("gradient " << worst_grad << ", Hessian " << worst_hess << ", Laplacian " << worst_lap);
  CHECK(worst_grad <= 1e-8);
  CHECK(worst_hess <= 1e-8);
  CHECK(worst_lap <= 1e-8);
  CHECK(s2.fallback_count == 0);
  // The standalone Laplacian is the same computation.
  const auto lap = laplacianSph2(s.geometry, s2, phi);
  for (std::size_t i : s.interior)
    CHECK(lap[i] == d.laplacian[i]);
}

TEST_CASE("the PPE stencil reproduces the SPH(2) Laplacian of any field", "[operators][exact]") {
  const Setup s = perturbedPatch(0.4);
  Sph2Settings exact;
  exact.min_stencil_dominance = 0.0; // the identity itself; the weak-row guard is tested below
  const Sph2Geometry s2 = buildSph2Geometry(s.geometry, exact);
  const PpeStencil stencil = ppeStencilSph2(s.geometry, s2);
  const auto phi = test::sample(s.points, [](const Vec2& r) {
    return std::sin(9 * r.x()) * std::cos(5 * r.y()) + r.x() * r.x() * r.x();
  });
  const auto via_stencil = applyStencil(s.geometry, stencil, phi);
  const auto direct = laplacianSph2(s.geometry, s2, phi);
  double scale = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    scale = std::max(scale, std::abs(direct[i]));
    worst = std::max(worst, std::abs(via_stencil[i] - direct[i]));
  }
  INFO("max |stencil - SPH(2)| = " << worst << ", max |SPH(2)| = " << scale);
  CHECK(worst <= 1e-10 * scale); // every particle, surface ones included
  CHECK(stencil.fallback_count == 0);
}

TEST_CASE("PPE stencil rows with a weak diagonal take Morris coefficients, the others stay SPH(2)",
          "[operators][exact]") {
  const Setup s = perturbedPatch(0.4);
  const double dominance = GENERATE(0.5, Sph2Settings{}.min_stencil_dominance);
  CAPTURE(dominance);
  const Sph2Geometry s2 = [&] {
    Sph2Settings guard;
    guard.min_stencil_dominance = dominance;
    return buildSph2Geometry(s.geometry, guard);
  }();
  const Sph2Geometry raw = [&] {
    Sph2Settings off;
    off.min_stencil_dominance = 0.0;
    return buildSph2Geometry(s.geometry, off);
  }();
  const PpeStencil guarded = ppeStencilSph2(s.geometry, s2);
  const PpeStencil sph2 = ppeStencilSph2(s.geometry, raw);
  const PpeStencil morris = ppeStencilMorris(s.geometry, s2.settings.eta2_factor);
  const auto& nl = s.geometry.neighbours;
  std::size_t weak = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    double diagonal = 0.0, magnitude = 0.0;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      diagonal += sph2.c[k];
      magnitude += std::abs(sph2.c[k]);
    }
    const bool expect_weak = diagonal < dominance * magnitude;
    CHECK(static_cast<bool>(guarded.weak_row[i]) == expect_weak);
    const PpeStencil& expected = expect_weak ? morris : sph2;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
      CHECK(guarded.c[k] == expected.c[k]);
    weak += expect_weak;
  }
  for (std::size_t i : s.interior)
    CHECK_FALSE(guarded.weak_row[i]); // full support: every c_ij > 0
  CHECK(guarded.fallback_count == weak);
}

TEST_CASE("divergences: corrected is exact for linear fields, near-surface switches on det L",
          "[operators][exact]") {
  const Setup s = perturbedPatch(0.25);
  std::vector<Vec2> v(s.points.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = Vec2(3 * s.points[i].x() + s.points[i].y(), -0.5 * s.points[i].y());
  const auto corrected = divergenceCorrected(s.geometry, v);
  const auto standard = divergenceStandard(s.geometry, v);
  const auto near = divergenceNearSurface(s.geometry, v, 0.8);
  for (std::size_t i : s.interior)
    CHECK(corrected[i] == Approx(2.5).epsilon(1e-8));
  std::size_t switched = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const bool surface = s.geometry.det_L[i] <= 0.8;
    switched += surface;
    CHECK(near[i] == (surface ? standard[i] : corrected[i]));
  }
  CHECK(switched > 0);
}

TEST_CASE("the moment matrix is close to the identity inside an ordered lattice", "[operators]") {
  // Wendland C2 at h = 1.3 dx: the lattice sum gives L = 0.974 I (det L about 0.95).
  const Setup s = perturbedPatch(0.0);
  for (std::size_t i : s.interior) {
    CHECK((s.geometry.L[i] - Eigen::Matrix2d::Identity()).norm() < 5e-2);
    CHECK(std::abs(s.geometry.L[i](0, 1)) < 1e-12);
    CHECK(s.geometry.det_L[i] == Approx(s.geometry.L[i].determinant()));
    CHECK(s.geometry.lambda_min[i] <= std::sqrt(s.geometry.det_L[i]) + 1e-12);
  }
}

TEST_CASE("geometry's pair values are the kernel's, bit for bit, for every kernel", "[operators]") {
  // A disordered cloud with two coincident points (r = 0: no gradient): the packed Wendland
  // C2 path (geometry.cpp) must agree with w() and dwdr() exactly, its sign bits included.
  std::vector<Vec2> points;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 13; ++j)
      points.emplace_back(0.01 * i + 0.003 * std::sin(7.0 * i + j),
                          0.01 * j + 0.003 * std::cos(3.0 * j - i));
  points.push_back(points[40]);
  const std::vector<double> volume(points.size(), 1e-4);
  for (const char* name : {"wendland_c2", "cubic_spline", "quintic_spline"}) {
    INFO(name);
    const Kernel kernel = makeKernel(name, 0.013);
    const Geometry g = buildGeometry(points, volume, kernel);
    std::size_t mismatches = 0, coincident = 0;
    std::visit(
        [&](const auto& k) {
          for (std::size_t p = 0; p < g.neighbours.pairCount(); ++p) {
            const double r = g.r_ij[p].norm();
            const Vec2 grad = r > 0.0 ? Vec2(-k.dwdr(r) / r * g.r_ij[p]) : Vec2::Zero();
            coincident += r == 0.0;
            mismatches += g.w_ij[p] != k.w(r) || g.grad_w[p] != grad ||
                          std::signbit(g.grad_w[p].x()) != std::signbit(grad.x()) ||
                          std::signbit(g.grad_w[p].y()) != std::signbit(grad.y());
          }
        },
        kernel);
    CHECK(coincident == 2);
    CHECK(mismatches == 0);
  }
}
