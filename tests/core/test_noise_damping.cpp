// The noise damping (scheme.noise_damping, physics/momentum.hpp noiseDampingAcceleration), in
// both forms: it must leave every linear velocity field alone, conserve momentum and remove
// energy from particle-scale noise; the biharmonic form must also spare a resolved flow.
#include "cases/scene_builder.hpp"
#include "physics/momentum.hpp"
#include "solver/simulation.hpp"
#include "solver/step_checks.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

using namespace isph2;

namespace {

constexpr double dx = 0.02;

struct Patch {
  std::vector<Vec2> points;
  std::vector<double> volume;
  std::vector<Kind> kind;
  Geometry geometry;
};

/// n x n (default 20 x 20) fluid particles off the lattice by up to 0.25 dx: every particle, the
/// edges' included, has a truncated or disordered support.
Patch disorderedPatch(int n = 20) {
  Patch p;
  p.points = test::lattice(n, n, dx, 0.25);
  p.volume.assign(p.points.size(), dx * dx);
  p.kind.assign(p.points.size(), Kind::Fluid);
  p.geometry = buildGeometry(p.points, p.volume, makeKernel("wendland_c2", 1.3 * dx));
  return p;
}

double largest(const std::vector<Vec2>& a) {
  double m = 0.0;
  for (const Vec2& x : a)
    m = std::max(m, x.norm());
  return m;
}

std::vector<Vec2> noise(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> v(n);
  for (Vec2& x : v)
    x = Vec2(u(rng), u(rng));
  return v;
}

} // namespace

TEST_CASE("noise damping leaves uniform flow, rigid rotation and shear alone, edges included",
          "[physics][noise_damping]") {
  const Patch p = disorderedPatch();
  REQUIRE(p.geometry.L_fallback_count == 0);
  const NoiseDampingForm form = GENERATE(NoiseDampingForm::Viscous, NoiseDampingForm::Biharmonic);
  INFO("form " << name(form));
  const auto damping = [&](const std::vector<Vec2>& v) {
    return noiseDampingAcceleration(p.geometry, form, 1.0, 1.3 * dx, v, p.kind);
  };
  // The scale of the term on noise of the same speed: what "zero" is measured against.
  const double scale = largest(damping(noise(p.points.size())));
  const Vec2 centre(0.2, 0.2);
  const std::vector<Vec2> uniform(p.points.size(), Vec2(0.3, -0.7));
  // Explicit Vec2 returns: an Eigen expression returned from a lambda would dangle.
  const auto rotation = test::sample<Vec2>(p.points, [&](const Vec2& r) -> Vec2 {
    return Vec2(-(r.y() - centre.y()), r.x() - centre.x()) / 0.2;
  });
  const auto shear =
      test::sample<Vec2>(p.points, [](const Vec2& r) -> Vec2 { return Vec2(4.0 * r.y(), 0.0); });
  for (const std::vector<Vec2>* v : {&uniform, &rotation, &shear}) {
    const double got = largest(damping(*v));
    INFO("largest acceleration " << got << " against " << scale << " on noise");
    CHECK(got <= 1e-10 * scale);
  }
}

namespace {

/// Energy decay rate -sum V v . a / sum V |v|^2 / 2 of the damping on field v [1/s], over the
/// particles at least `margin` from the patch's edges.
double decayRate(const Patch& p, NoiseDampingForm form, const std::vector<Vec2>& v,
                 double margin = 0.0) {
  const auto a = noiseDampingAcceleration(p.geometry, form, 1.0, 1.3 * dx, v, p.kind);
  double power = 0.0, energy = 0.0;
  const double hi = std::sqrt(static_cast<double>(v.size())) * dx - margin;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& r = p.points[i];
    if (std::min(r.x(), r.y()) < margin || std::max(r.x(), r.y()) > hi)
      continue;
    power += p.volume[i] * v[i].dot(a[i]);
    energy += 0.5 * p.volume[i] * v[i].squaredNorm();
  }
  return -power / energy;
}

} // namespace

TEST_CASE("noise damping conserves momentum and removes energy from noise",
          "[physics][noise_damping]") {
  const Patch p = disorderedPatch();
  const NoiseDampingForm form = GENERATE(NoiseDampingForm::Viscous, NoiseDampingForm::Biharmonic);
  INFO("form " << name(form));
  const std::vector<Vec2> v = noise(p.points.size());
  const auto a = noiseDampingAcceleration(p.geometry, form, 1.0, 1.3 * dx, v, p.kind);
  Vec2 momentum = Vec2::Zero();
  double magnitude = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    momentum += p.volume[i] * a[i];
    magnitude += p.volume[i] * a[i].norm();
  }
  CHECK(momentum.norm() <= 1e-12 * magnitude);
  // Noise of one-particle scale decays at about lambda per second or faster (for the viscous
  // form: nu_n / h^2 = lambda).
  const double rate = decayRate(p, form, v);
  INFO("decay rate " << rate << " 1/s at lambda 1");
  CHECK(rate >= 1.0);
}

// What the biharmonic form is for: at the same decay of noise, a resolved vortex (the
// Taylor-Green field at 50 particles per wavelength, as cases/taylor_green.toml) loses far
// less. Measured away from a 40 x 40 patch's edges (Taylor-Green is periodic: it has none;
// the biharmonic term reaches four supports): the viscous form damps the vortex at
// 1.4e-4 of its noise rate (Taylor-Green's velocity error doubles at lambda 20), the
// biharmonic form at -1.8e-6: its power on part of a domain may have either sign (over a whole
// domain it only removes energy, N~ being symmetric to 0.15 %), so its size is what is bounded.
TEST_CASE("biharmonic noise damping spares a resolved vortex far more than the viscous form",
          "[physics][noise_damping]") {
  const Patch p = disorderedPatch(40);
  const double k = 2.0 * M_PI, margin = 12.0 * dx;
  const auto vortex = test::sample<Vec2>(p.points, [k](const Vec2& r) -> Vec2 {
    return Vec2(-std::cos(k * r.x()) * std::sin(k * r.y()),
                std::sin(k * r.x()) * std::cos(k * r.y()));
  });
  const std::vector<Vec2> white = noise(p.points.size());
  double selectivity[2];
  for (const NoiseDampingForm form : {NoiseDampingForm::Viscous, NoiseDampingForm::Biharmonic})
    selectivity[static_cast<int>(form)] =
        decayRate(p, form, vortex, margin) / decayRate(p, form, white, margin);
  INFO("vortex rate / noise rate: viscous " << selectivity[0] << ", biharmonic " << selectivity[1]);
  CHECK(std::abs(selectivity[1]) <= 0.05 * selectivity[0]); // measured: 1/78
}

TEST_CASE("noise damping acts between fluid particles only", "[physics][noise_damping]") {
  Patch p = disorderedPatch();
  for (std::size_t i = 0; i < p.points.size(); ++i)
    if (p.points[i].x() < 0.1)
      p.kind[i] = Kind::Wall;
  std::vector<Vec2> v(p.points.size(), Vec2::Zero());
  for (std::size_t i = 0; i < v.size(); ++i)
    if (p.kind[i] == Kind::Wall)
      v[i] = Vec2(1.0, 0.0); // a moving wall: the fluid must not feel it through this term
  const auto a = noiseViscousAcceleration(p.geometry, 1.0, v, p.kind);
  for (std::size_t i = 0; i < v.size(); ++i)
    CHECK(a[i].norm() == 0.0);
}

namespace {

struct StillWater {
  double first_peak = 0.0;  ///< largest kinetic energy up to t = 0.2 s [J/m]
  double largest = 0.0;     ///< largest kinetic energy of the run [J/m]
  double energy_rise = 0.0; ///< largest total energy less the initial one [J/m]
  double initial = 0.0;     ///< the initial total energy [J/m]
};

/// Disordered still water (2.5 cm, disorder 0.25 dx, shifting) to 1.2 s.
StillWater disorderedStillWater(double noise_damping, NoiseDampingForm form,
                                ProjectionForm projection) {
  CaseDefinition d = test::hydrostaticTankCase(0.025, 0.5, 0.3);
  d.initial.disorder = 0.25;
  d.physics.kinematic_viscosity = 1e-6;
  d.scheme.shifting.enabled = true;
  d.scheme.ppe.projection = projection;
  d.scheme.noise_damping = noise_damping;
  d.scheme.noise_damping_form = form;
  Simulation sim(d, buildParticles(d));
  const Energies e0 = energies(sim.state(), d.physics.gravity);
  StillWater w;
  w.initial = e0.kinetic + e0.potential;
  w.energy_rise = -INFINITY;
  while (sim.state().time < 1.2 - 1e-9) {
    const StepDiagnostics& g = sim.step();
    if (g.time <= 0.2 + 1e-9)
      w.first_peak = std::max(w.first_peak, g.kinetic_energy);
    w.largest = std::max(w.largest, g.kinetic_energy);
    w.energy_rise = std::max(w.energy_rise, g.total_energy - w.initial);
  }
  return w;
}

} // namespace

// The still-water criteria (kinetic energy never above twice its first peak, total
// energy never above its initial value, relative 1e-5), on a coarse tank for 1.2 s: without
// the noise damping this run gains energy from about 0.5 s (with the paper's single projection
// the kinetic energy reaches 550 times its first peak). The viscous form is held with the
// quadratic projection, the biharmonic one with the paper's.
TEST_CASE("noise damping keeps disordered still water from gaining energy",
          "[physics][noise_damping]") {
  const auto [lambda, form, projection] =
      GENERATE(std::make_tuple(6.0, NoiseDampingForm::Viscous, ProjectionForm::Quadratic),
               std::make_tuple(4.0, NoiseDampingForm::Biharmonic, ProjectionForm::Single));
  INFO("lambda " << lambda << ", form " << name(form) << ", projection " << name(projection));
  const StillWater w = disorderedStillWater(lambda, form, projection);
  INFO("kinetic energy: first peak " << w.first_peak << ", largest " << w.largest
                                     << "; total energy rise " << w.energy_rise << " of "
                                     << w.initial << " J/m");
  CHECK(w.largest <= 2.0 * w.first_peak);
  CHECK(w.energy_rise <= 1e-5 * w.initial);
}

namespace {

/// N~ (noiseDampingAcceleration's operator per unit lambda h^2) as a dense matrix over the
/// fluid velocities of patch p: column c is its action on the c-th unit velocity.
Eigen::MatrixXd denseNoiseOperator(const Patch& p) {
  const std::size_t m = p.points.size();
  const double h = 1.3 * dx;
  Eigen::MatrixXd A(2 * m, 2 * m);
  for (std::size_t c = 0; c < 2 * m; ++c) {
    std::vector<Vec2> v(m, Vec2::Zero());
    v[c / 2][static_cast<int>(c % 2)] = 1.0;
    const std::vector<Vec2> a = noiseViscousAcceleration(p.geometry, h * h, v, p.kind);
    for (std::size_t r = 0; r < m; ++r)
      for (int k = 0; k < 2; ++k)
        A(static_cast<Eigen::Index>(2 * r + k), static_cast<Eigen::Index>(c)) = a[r][k];
  }
  return A;
}

/// A 12 x 12 patch at `spacing` dx, disordered by 0.25 of it, each particle of volume dx^2
/// (compressed: the impact clusters of the dam break, docs/projection_stability.md).
Patch compressedPatch(double spacing) {
  Patch p;
  p.points = test::lattice(12, 12, spacing * dx, 0.25);
  p.volume.assign(p.points.size(), dx * dx);
  p.kind.assign(p.points.size(), Kind::Fluid);
  p.geometry = buildGeometry(p.points, p.volume, makeKernel("wendland_c2", 1.3 * dx));
  return p;
}

} // namespace

// The substeps come from a bound on N~'s spectrum that each step computes (Gershgorin on its
// pair part). The bound must hold where particles are crowded too: there |mu| grows like
// 1 / spacing^2, past the fixed 16 the limit assumed before (measured 2026-12-25: |mu| 7.2 at
// 1 dx, 27.5 at 0.5 dx, 55 at 0.35 dx; bound / |mu| 1.45-1.9).
TEST_CASE("the noise damping's spectral bound holds, crowded particles included",
          "[physics][noise_damping]") {
  const double spacing = GENERATE(1.0, 0.5, 0.35);
  const Patch p = compressedPatch(spacing);
  const Eigen::VectorXcd mu =
      Eigen::EigenSolver<Eigen::MatrixXd>(denseNoiseOperator(p), false).eigenvalues();
  const double largest_mu = mu.cwiseAbs().maxCoeff();
  const double bound = noiseDampingSpectralBound(p.geometry, p.kind);
  INFO("spacing " << spacing << " dx: |mu| up to " << largest_mu << ", bound " << bound);
  CHECK(largest_mu <= bound);
  CHECK(mu.real().maxCoeff() <= 1e-10 * largest_mu); // N~ damps: no eigenvalue above 0
  if (spacing < 0.5)
    CHECK(largest_mu > 16.0); // what the fixed limit assumed at most
}

// With the substeps from that bound the biharmonic damping, alone and explicit, takes energy
// out of noise on a crowded cluster at the dam break's dt (5e-4 s, lambda 4); the single step
// the fixed limit allowed there amplifies it.
TEST_CASE("substepped noise damping decays noise on a crowded cluster",
          "[physics][noise_damping]") {
  const Patch p = compressedPatch(0.35);
  const double lambda = 4.0, dt = 5e-4, h = 1.3 * dx;
  const double mu = noiseDampingSpectralBound(p.geometry, p.kind);
  const int substeps = noiseDampingSubsteps(NoiseDampingForm::Biharmonic, lambda, mu, dt);
  const auto energyAfter = [&](int n) {
    std::vector<Vec2> v = noise(p.points.size());
    for (int step = 0; step < 20 * n; ++step) {
      const auto a =
          noiseDampingAcceleration(p.geometry, NoiseDampingForm::Biharmonic, lambda, h, v, p.kind);
      for (std::size_t i = 0; i < v.size(); ++i)
        v[i] += (dt / n) * a[i];
    }
    double e = 0.0;
    for (const Vec2& x : v)
      e += x.squaredNorm();
    return e;
  };
  double start = 0.0;
  for (const Vec2& x : noise(p.points.size()))
    start += x.squaredNorm();
  INFO("bound " << mu << ", " << substeps << " substeps; sum |v|^2 " << start << " -> "
                << energyAfter(substeps) << " (substepped), " << energyAfter(1) << " (one step)");
  CHECK(substeps > 1);
  CHECK(energyAfter(substeps) < start);
  CHECK(energyAfter(1) > start);
}
