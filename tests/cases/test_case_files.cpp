// Every case file shipped in cases/ loads, validates and says what its comments say.
#include "cases/case_loader.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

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

TEST_CASE("absent keys keep the structs' defaults", "[cases]") {
  const CaseDefinition d = loadCase(casePath("dam_break.toml"));
  CHECK(d.scheme.h_over_dx == SchemeSettings::isph2().h_over_dx);
  CHECK(d.scheme.kernel == SchemeSettings::isph2().kernel);
  CHECK(d.time.cfl == TimeSettings{}.cfl);
  CHECK(d.scheme.solver.tolerance == SchemeSettings::isph2().solver.tolerance);
  CHECK(d.output.diagnostics_interval == OutputSettings{}.diagnostics_interval);
}
