// Too few or collinear neighbours: no NaN anywhere, a documented lower-order operator, and
// a count of how often that happened.
#include "operators/basic_operators.hpp"
#include "pointcloud/point_cloud.hpp"
#include "operators/sph2_operators.hpp"
#include "surface/free_surface.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

using namespace isph2;

namespace {

/// A patch, a line of particles, a pair and a lone particle: every degenerate case at once.
std::vector<Vec2> degenerateCloud(double dx) {
  std::vector<Vec2> points = test::lattice(8, 8, dx, 0.1);
  for (int k = 0; k < 6; ++k)
    points.emplace_back(20 * dx + k * dx, 0.0); // collinear line
  points.emplace_back(40 * dx, 0.0);            // a pair
  points.emplace_back(40.7 * dx, 0.0);
  points.emplace_back(60 * dx, 60 * dx); // alone
  points.emplace_back(60 * dx, 60 * dx); // and a duplicate of it
  return points;
}

bool allFinite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x))
      return false;
  return true;
}

} // namespace

TEST_CASE("degenerate neighbourhoods fall back without NaN and are counted", "[fallback]") {
  const double dx = 0.01;
  const auto points = degenerateCloud(dx);
  const std::vector<double> volume(points.size(), dx * dx);
  const Geometry g = buildGeometry(points, volume, makeKernel("wendland_c2", 1.3 * dx));
  const Sph2Geometry s = buildSph2Geometry(g);
  const std::size_t n = points.size();
  // The line (6), the pair (2) and the lone pair of duplicates (2) have singular L_i.
  CHECK(g.L_fallback_count == 10);
  CHECK(s.fallback_count >= 10);
  for (std::size_t i = n - 10; i < n; ++i) {
    CHECK(g.L_fallback[i] == 1);
    CHECK(s.fallback[i] == 1);
  }
  const auto phi = test::sample(points, test::Quadratic{});
  const Sph2Derivatives d = sph2Derivatives(g, s, phi);
  const auto morris = laplacianMorris(g, phi);
  const auto standard = gradientStandard(g, phi);
  for (std::size_t i = 0; i < n; ++i) {
    INFO("particle " << i);
    CHECK(d.gradient[i].allFinite());
    CHECK(d.hessian[i].allFinite());
    CHECK(std::isfinite(d.laplacian[i]));
    if (s.fallback[i]) {
      CHECK(d.laplacian[i] == morris[i]);
      CHECK(d.hessian[i][0] == 0.5 * morris[i]);
    }
    if (g.L_fallback[i])
      CHECK(d.gradient[i] == standard[i]);
  }
  CHECK(d.fallback_count == s.fallback_count);
  CHECK(allFinite(applyStencil(g, ppeStencilSph2(g, s), phi)));
  std::vector<Vec2> v(n, Vec2(1, 2));
  CHECK(allFinite(divergenceCorrected(g, v)));
  CHECK(allFinite(divergenceNearSurface(g, v)));
  const SurfaceResult surface = detectFreeSurface(g, SurfaceSettings{});
  for (std::size_t i = n - 10; i < n; ++i)
    CHECK(surface.free_surface[i] == 1);
  for (const Vec2& normal : surface.normal)
    CHECK(normal.allFinite());
}

TEST_CASE("point-cloud entry points validate their input", "[fallback]") {
  const auto points = test::lattice(5, 5, 0.1);
  PointCloudSettings cloud;
  CHECK_THROWS_WITH(analyseFreeSurface(points, {}, cloud, {}),
                    Catch::Contains("spacing"));
  cloud.spacing = 0.1;
  CHECK_NOTHROW(analyseFreeSurface(points, {}, cloud, {}));
  const std::vector<double> bad_volume(points.size(), -1.0);
  CHECK_THROWS_WITH(analyseFreeSurface(points, bad_volume, cloud, {}), Catch::Contains("volume"));
  CHECK_THROWS_WITH(analyseFreeSurface({}, {}, cloud, {}), Catch::Contains("no points"));
  CHECK_THROWS_WITH(parseSurfaceMethod("marone"), Catch::Contains("marone"));
  CHECK_THROWS_WITH(parseDerivativeOperator("sph3"), Catch::Contains("sph3"));
  SurfaceSettings surface;
  surface.lambda_interior = 0.1; // below lambda_surface
  CHECK_THROWS_WITH(analyseFreeSurface(points, {}, cloud, surface),
                    Catch::Contains("lambda_interior"));
}
