// Every case file shipped in cases/ loads, validates and says what its comments say.
#include "cases/case_loader.hpp"
#include "cases/initial_fields.hpp"
#include "cases/scene_builder.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>

using namespace isph2;
namespace fs = std::filesystem;

namespace {
std::string casePath(const std::string& name) { return std::string(ISPH2_CASES_DIR) + "/" + name; }
} // namespace

TEST_CASE("every file in cases/ loads and validates", "[cases]") {
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(ISPH2_CASES_DIR)) {
    if (entry.path().extension() != ".toml")
      continue;
    INFO(entry.path().string());
    const LoadedCase c = loadCaseFile(entry.path().string());
    CHECK(c.definition.name == entry.path().stem().string());
    CHECK_NOTHROW(c.definition.validate());
    CHECK_FALSE(c.definition.fluid.empty());
    CHECK(c.definition.observables != ObservableSet::None);
    // The effective document is itself a valid case file giving the same definition.
    const CaseDefinition again = loadCaseText(c.effective_toml, entry.path().string()).definition;
    CHECK(again.dx == c.definition.dx);
    CHECK(again.time.dt == c.definition.time.dt);
    CHECK(again.time.end_time == c.definition.time.end_time);
    ++count;
  }
  CHECK(count >= 5);
}

TEST_CASE("every case runs coarser by overriding one key", "[cases]") {
  for (const char* name : {"hydrostatic.toml", "dam_break.toml", "dam_break_mm2.toml",
                           "rotating_square.toml", "taylor_green.toml"}) {
    INFO(name);
    CaseOverrides o;
    o.sets = {"resolution.dx=0.05"};
    const CaseDefinition d = loadCase(casePath(name), o);
    CHECK(d.dx == 0.05);
  }
}

TEST_CASE("the paper's dam break is as docs/method.md section 4 says", "[cases]") {
  const CaseDefinition d = loadCase(casePath("dam_break.toml"));
  REQUIRE(d.tank);
  CHECK(d.tank->width == 3.0);
  CHECK(d.tank->height == 1.0);
  REQUIRE(d.fluid.size() == 1);
  CHECK(d.fluid[0].size == Vec2(0.4, 0.4));
  CHECK(d.dx == 0.005);
  CHECK(d.time.dt == 5e-4);
  CHECK(d.time.end_time == 3.0);
  REQUIRE(d.physics.gravity);
  CHECK(d.physics.gravity->y() == -9.81);
  CHECK(d.physics.kinematic_viscosity == 1e-6);
  CHECK(d.observables == ObservableSet::DamBreak);
  CHECK(d.scheme.preset == "isph2");
  // Default domain: the tank with room for splashes above it and the wall layers around it.
  CHECK(d.domain_lo.x() < 0.0);
  CHECK(d.domain_hi.x() > 3.0);
  CHECK(d.domain_hi.y() >= 1.5);
}

TEST_CASE("the paper's rotating square is as docs/method.md section 4 says", "[cases]") {
  const CaseDefinition d = loadCase(casePath("rotating_square.toml"));
  CHECK_FALSE(d.tank);
  CHECK_FALSE(d.physics.gravity);
  CHECK(d.physics.kinematic_viscosity == 0.0);
  CHECK(d.initial.velocity == InitialVelocity::RigidRotation);
  CHECK(d.initial.omega == 1.0);
  CHECK(d.initial.pressure == InitialPressure::RotatingSquareSeries);
  CHECK(d.scheme.xsph.epsilon == 0.05);
  CHECK(d.scheme.surface.det_surface == 0.6); // the paper's; higher peels the sides (case file)
  CHECK(d.dx == 0.005);
  CHECK(d.time.dt == 1e-4);
  // Room for the corners' arms to t = 3 s: a tip flying straight on reaches (-1, 2).
  CHECK((d.domain_lo.array() < -2.0).all());
  CHECK((d.domain_hi.array() > 2.0).all());
}

TEST_CASE("Taylor-Green is periodic at Re = 100", "[cases]") {
  const CaseDefinition d = loadCase(casePath("taylor_green.toml"));
  CHECK(d.periodic.x);
  CHECK(d.periodic.y);
  CHECK(d.initial.speed * (d.periodic.hi.x() - d.periodic.lo.x()) /
            d.physics.kinematic_viscosity ==
        Approx(100.0));
  CHECK(d.initial.velocity == InitialVelocity::TaylorGreen);
  CHECK(d.initial.pressure == InitialPressure::TaylorGreen);
}

TEST_CASE("the standing wave is the linear mode its case file describes", "[cases]") {
  const CaseDefinition d = loadCase(casePath("standing_wave.toml"));
  REQUIRE(d.tank);
  CHECK(d.initial.velocity == InitialVelocity::StandingWave);
  CHECK(d.initial.mode == 4);
  CHECK(d.initial.speed == 0.05);
  CHECK(d.initial.pressure == InitialPressure::Hydrostatic);
  const double L = d.tank->width, H = 0.3, U = d.initial.speed;
  const double k = d.initial.mode * std::numbers::pi / L;
  // The comment's period 0.400 s.
  CHECK(2 * std::numbers::pi / std::sqrt(9.81 * k * std::tanh(k * H)) ==
        Approx(0.400).margin(5e-4));
  auto v = [&](double x, double y) { return standingWaveVelocity(Vec2(x, y), L, H, 4, U); };
  // No flow through the walls and the floor; U upwards at the first antinode's surface.
  CHECK(std::abs(v(0.0, 0.2).x()) < 1e-15);
  CHECK(std::abs(v(L, 0.2).x()) < 1e-15);
  CHECK(std::abs(v(0.1, 0.0).y()) < 1e-15);
  CHECK(v(0.0, H).y() == Approx(U * std::tanh(k * H)));
  CHECK(v(L / 8, H).x() == Approx(-U)); // the first node: horizontal speed U
  // Divergence- and curl-free (central differences, step 1e-5 m; the field varies on 1/k).
  const double e = 1e-5;
  for (const Vec2& r : {Vec2(0.03, 0.29), Vec2(0.17, 0.21), Vec2(0.41, 0.05)}) {
    const Vec2 dvdx = (v(r.x() + e, r.y()) - v(r.x() - e, r.y())) / (2 * e);
    const Vec2 dvdy = (v(r.x(), r.y() + e) - v(r.x(), r.y() - e)) / (2 * e);
    CHECK(std::abs(dvdx.x() + dvdy.y()) < 1e-6 * U * k);
    CHECK(std::abs(dvdx.y() - dvdy.x()) < 1e-6 * U * k);
  }
  // The particles get it: the fastest fluid particle is a surface one at U (to a spacing).
  const ParticleSet p = buildParticles(d);
  double fastest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid)
      fastest = std::max(fastest, p.velocity[i].norm());
  CHECK(fastest == Approx(U).epsilon(0.15));
}

TEST_CASE("the periodic flume is the walled standing wave without its side walls", "[cases]") {
  const CaseDefinition walled = loadCase(casePath("standing_wave.toml"));
  const CaseDefinition flume = loadCase(casePath("standing_wave_flume.toml"));
  REQUIRE(flume.tank);
  CHECK(flume.periodic.x);
  CHECK_FALSE(flume.periodic.y);
  CHECK(flume.periodic.hi.x() == flume.tank->width);
  const ParticleSet a = buildParticles(walled), b = buildParticles(flume);
  // The same water and the same wave.
  std::vector<std::size_t> fluid_a, fluid_b;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.kind[i] == Kind::Fluid)
      fluid_a.push_back(i);
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.kind[i] == Kind::Fluid)
      fluid_b.push_back(i);
  REQUIRE(fluid_a.size() == fluid_b.size());
  for (std::size_t k = 0; k < fluid_a.size(); ++k) {
    CHECK(a.position[fluid_a[k]] == b.position[fluid_b[k]]);
    CHECK(a.velocity[fluid_a[k]] == b.velocity[fluid_b[k]]);
  }
  // The floor only, its normal straight down everywhere, the seam's wall particles included,
  // and every dummy takes the wall particle straight above it.
  const double support = 2.0 * flume.scheme.h_over_dx * flume.dx; // Wendland C2
  const std::vector<Vec2> normal = wallNormals(b, support, flume.periodic);
  const std::vector<std::int64_t> mirror = dummyMirrors(b, flume.periodic);
  std::size_t walls = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.kind[i] == Kind::Fluid)
      continue;
    INFO("boundary particle " << i << " at (" << b.position[i].x() << ", " << b.position[i].y()
                              << ")");
    CHECK(b.position[i].x() > 0.0);
    CHECK(b.position[i].x() < flume.tank->width);
    CHECK(b.position[i].y() < 0.0);
    if (b.kind[i] == Kind::Wall) {
      ++walls;
      CHECK(normal[i].x() == Approx(0.0).margin(1e-12));
      CHECK(normal[i].y() == Approx(-1.0));
    } else {
      REQUIRE(mirror[i] >= 0);
      CHECK(b.position[static_cast<std::size_t>(mirror[i])].x() == Approx(b.position[i].x()));
    }
  }
  CHECK(walls == 50); // one row of 0.5 m / 1 cm
}

TEST_CASE("absent keys keep the structs' defaults", "[cases]") {
  const CaseDefinition d = loadCase(casePath("dam_break.toml"));
  CHECK(d.scheme.h_over_dx == SchemeSettings::isph2().h_over_dx);
  CHECK(d.scheme.kernel == SchemeSettings::isph2().kernel);
  CHECK(d.time.cfl == TimeSettings{}.cfl);
  CHECK(d.scheme.solver.tolerance == SchemeSettings::isph2().solver.tolerance);
  CHECK(d.output.diagnostics_interval == OutputSettings{}.diagnostics_interval);
}

TEST_CASE("the isph2 preset damps particle-scale noise by default, the conventional preset and "
          "noise_damping = 0 do not",
          "[cases]") {
  // The I-SPH(2) default since 2026-12-22 (docs/projection_stability.md): the biharmonic form
  // at 4 1/s. The paper's schemes stay one key away.
  const CaseDefinition d = loadCase(casePath("hydrostatic.toml"));
  CHECK(d.scheme.noise_damping == 4.0);
  CHECK(d.scheme.noise_damping_form == NoiseDampingForm::Biharmonic);
  CaseOverrides conventional;
  conventional.scheme_preset = "conventional";
  CHECK(loadCase(casePath("hydrostatic.toml"), conventional).scheme.noise_damping == 0.0);
  CaseOverrides paper;
  paper.sets = {"scheme.noise_damping=0"};
  CHECK(loadCase(casePath("hydrostatic.toml"), paper).scheme.noise_damping == 0.0);
}
