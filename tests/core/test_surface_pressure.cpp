// The extrapolated surface pressure (scheme.surface_pressure): the local surface line
// (surface/surface_plane.hpp) and the PPE's extrapolation rows (pressure/ppe.hpp).
#include "cases/scene_builder.hpp"
#include "kernels/kernels.hpp"
#include "operators/geometry.hpp"
#include "solver/simulation.hpp"
#include "surface/free_surface.hpp"
#include "surface/surface_plane.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace isph2;

namespace {

struct Block {
  double dx = 0.01;
  std::vector<Vec2> position;
  std::vector<Kind> kind;
  Geometry geometry;
  std::vector<std::uint8_t> surface;
  std::vector<Vec2> normal; ///< the detector's, at surface particles
};

/// A 24 x 8 lattice block sheared so that every row lies on y = y0 + slope x.
Block block(double slope) {
  Block b;
  for (const Vec2& r : test::lattice(24, 8, b.dx))
    b.position.emplace_back(r.x(), r.y() + slope * r.x());
  b.kind.assign(b.position.size(), Kind::Fluid);
  const std::vector<double> volume(b.position.size(), b.dx * b.dx);
  const Kernel kernel = makeKernel("wendland_c2", 1.3 * b.dx);
  b.geometry = buildGeometry(b.position, volume, kernel);
  SurfaceResult detected = detectFreeSurface(b.geometry, SurfaceSettings{});
  b.surface = std::move(detected.free_surface);
  b.normal = std::move(detected.normal);
  return b;
}

bool topRowAwayFromEnds(const Block& b, std::size_t i, double slope) {
  return b.position[i].y() - slope * b.position[i].x() > 7 * b.dx && b.position[i].x() > 4 * b.dx &&
         b.position[i].x() < 20 * b.dx;
}

} // namespace

TEST_CASE("the local surface line lies on a straight top row and measures a particle's offset "
          "from it",
          "[surface][surface_pressure]") {
  const Kernel kernel = makeKernel("wendland_c2", 1.3 * 0.01);
  SECTION("a tilted straight row: the line is the row, every height 0") {
    const double slope = 0.1;
    const Block b = block(slope);
    const auto planes = localSurfacePlanes(b.geometry, kernel, b.kind, b.surface, b.normal);
    const Vec2 normal = Vec2(-slope, 1.0).normalized();
    int checked = 0;
    for (std::size_t i = 0; i < b.position.size(); ++i)
      if (topRowAwayFromEnds(b, i, slope)) {
        REQUIRE(b.surface[i]);
        REQUIRE(planes[i].valid);
        CHECK(planes[i].normal.dot(normal) == Approx(1.0).margin(1e-12));
        CHECK(planes[i].height == Approx(0.0).margin(1e-12));
        ++checked;
      }
    CHECK(checked == 16);
  }
  SECTION("one particle of a flat row lifted by a quarter spacing: the line passes under it by "
          "the lift times its neighbours' share of the weights") {
    const Block b = block(0.0);
    Block lifted = b;
    std::size_t top = 0; // the top-row particle at x = 12.5 dx
    for (std::size_t i = 0; i < b.position.size(); ++i)
      if (b.position[i].y() > 7 * b.dx && std::abs(b.position[i].x() - 12.5 * b.dx) < 1e-9)
        top = i;
    const double lift = 0.25 * b.dx;
    lifted.position[top].y() += lift;
    const std::vector<double> volume(b.position.size(), b.dx * b.dx);
    lifted.geometry = buildGeometry(lifted.position, volume, kernel);
    SurfaceResult detected = detectFreeSurface(lifted.geometry, SurfaceSettings{});
    const auto planes = localSurfacePlanes(lifted.geometry, kernel, lifted.kind,
                                           detected.free_surface, detected.normal);
    REQUIRE(planes[top].valid);
    CHECK(planes[top].normal.dot(Vec2(0, 1)) == Approx(1.0).margin(1e-12));
    // The row's neighbours at +-dx and +-2 dx along it (the support is 2.6 dx), a quarter
    // spacing below, against w(0) for itself.
    const auto w = [&](double along) {
      const double r = std::hypot(along, lift);
      return std::visit([r](const auto& k) { return k.w(r); }, kernel);
    };
    const double others = 2 * w(b.dx) + 2 * w(2 * b.dx);
    const double w0 = std::visit([](const auto& k) { return k.w(0.0); }, kernel);
    CHECK(planes[top].height == Approx(-lift * others / (w0 + others)).epsilon(1e-9));
  }
}

TEST_CASE("with the extrapolated surface pressure the surface particles take the pressure of "
          "their neighbours' linear field, and a lattice tank stays at rest",
          "[solver][surface_pressure]") {
  CaseDefinition d = test::hydrostaticTankCase(0.02);
  d.scheme.ppe.surface_pressure = SurfacePressure::Extrapolated;
  SECTION("the lattice: surface rows on their line, p = 0 there, the tank at rest") {
    Simulation sim(d, buildParticles(d));
    for (int s = 0; s < 20; ++s)
      sim.step();
    const ParticleSet& p = sim.state();
    double fastest = 0.0, surface_pressure = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::Fluid) {
        fastest = std::max(fastest, p.velocity[i].norm());
        if (p.free_surface[i])
          surface_pressure = std::max(surface_pressure, std::abs(p.pressure[i]));
      }
    CHECK(fastest < 1e-9);
    CHECK(surface_pressure < 1e-6); // Pa
  }
  SECTION("a disordered surface: a surface particle's pressure is rho g times its depth under "
          "its line (to 15 %), where the paper's scheme gives 0") {
    d.initial.disorder = 0.25;
    Simulation sim(d, buildParticles(d));
    sim.step();
    const ParticleSet& p = sim.state();
    const Kernel kernel = makeKernel(d.scheme.kernel, d.scheme.h_over_dx * d.dx);
    const Geometry g = buildGeometry(p.position, p.volume, kernel);
    const auto planes = localSurfacePlanes(g, kernel, p.kind, p.free_surface, p.surface_normal);
    int checked = 0, off_line = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::Fluid || !p.free_surface[i] || !planes[i].valid)
        continue;
      const double expected = 1000.0 * 9.81 * planes[i].normal.y() * planes[i].height;
      if (std::abs(expected) < 5.0) // Pa: offsets under 0.5 mm, the fit's scatter dominates
        continue;
      INFO("particle " << i << " at " << p.position[i].transpose() << ": p " << p.pressure[i]
                       << " Pa, rho g H " << expected << " Pa");
      CHECK(p.pressure[i] == Approx(expected).epsilon(0.15));
      ++checked;
      off_line += expected < 0.0;
    }
    CHECK(checked >= 5);
    CHECK(off_line >= 1); // particles above their line get negative pressures, too
  }
}
