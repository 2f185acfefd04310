// Command-line overrides: --scheme switches the preset under the file's own [scheme] keys,
// --set replaces any key (with TOML-typed values), --until replaces time.end, and the
// effective document records them.
#include "cases/case_loader.hpp"

#include <catch2/catch.hpp>

using namespace isph2;

namespace {

const std::string kCase = R"(
[geometry]
tank = { width = 1.0, height = 0.5 }
fluid = [{ origin = [0.0, 0.0], size = [0.2, 0.2] }]
[resolution]
dx = 0.01
[physics]
gravity = [0.0, -9.81]
[time]
dt = 5e-4
end = 0.1
[scheme]
alpha = 0.02
)";

CaseDefinition load(const CaseOverrides& o) { return loadCaseText(kCase, "case.toml", o).definition; }

} // namespace

TEST_CASE("the preset defaults to isph2 and --scheme conventional switches it", "[cases][overrides]") {
  const CaseDefinition plain = load({});
  CHECK(plain.scheme.preset == "isph2");
  CHECK(plain.scheme.ppe.laplacian == SchemeSettings::isph2().ppe.laplacian);

  CaseOverrides o;
  o.scheme_preset = "conventional";
  const CaseDefinition conv = load(o);
  const SchemeSettings reference = SchemeSettings::conventional();
  CHECK(conv.scheme.preset == reference.preset);
  CHECK(conv.scheme.ppe.laplacian == reference.ppe.laplacian);
  CHECK(conv.scheme.ppe.divergence == reference.ppe.divergence);
  CHECK(conv.scheme.pressure_gradient == reference.pressure_gradient);
  CHECK(conv.scheme.surface.method == reference.surface.method);
  // The file's explicit [scheme] key still applies on top of the switched preset.
  CHECK(conv.scheme.ppe.alpha == 0.02);
}

TEST_CASE("an unknown --scheme preset is an error naming it", "[cases][overrides]") {
  CaseOverrides o;
  o.scheme_preset = "fancy";
  CHECK_THROWS_WITH(load(o), Catch::Contains("scheme.preset") && Catch::Contains("fancy") &&
                                 Catch::Contains("case.toml"));
}

TEST_CASE("the values of --set are TOML values", "[cases][overrides]") {
  CaseOverrides o;
  o.sets = {"resolution.dx=0.02",          // float
            "solver.max_iterations=50",    // integer
            "solver.warm_start=false",     // boolean
            "solver.type=umfpack",         // bare word: a string
            "scheme.divergence=\"standard\"", // quoted string
            "physics.gravity=[0, -1.62]",  // array (integers are accepted as numbers)
            "scheme.surface.method=det",   // a key of a sub-table
            "scheme.shifting.enabled=true",
            "geometry.tank.width = 2",     // spaces around '=' and into an inline table
            "case.name=renamed"};
  const CaseDefinition d = load(o);
  CHECK(d.dx == 0.02);
  CHECK(d.scheme.solver.max_iterations == 50);
  CHECK_FALSE(d.scheme.solver.warm_start);
  CHECK(d.scheme.solver.kind == LinearSolverKind::Umfpack);
  CHECK(d.scheme.ppe.divergence == DivergenceForm::Standard);
  REQUIRE(d.physics.gravity);
  CHECK(*d.physics.gravity == Vec2(0.0, -1.62));
  CHECK(d.scheme.surface.method == parseSurfaceMethod("det"));
  CHECK(d.scheme.shifting.enabled);
  REQUIRE(d.tank);
  CHECK(d.tank->width == 2.0);
  CHECK(d.name == "renamed");
}

TEST_CASE("a --set can add a section the file does not have", "[cases][overrides]") {
  CaseOverrides o;
  o.sets = {"output.interval=0.5", "initial.pressure=hydrostatic"};
  const CaseDefinition d = load(o);
  CHECK(d.output.interval == 0.5);
  CHECK(d.initial.pressure == InitialPressure::Hydrostatic);
}

TEST_CASE("a --set of scheme.preset wins over --scheme and a later --set wins", "[cases][overrides]") {
  CaseOverrides o;
  o.scheme_preset = "conventional";
  o.sets = {"scheme.preset=isph2", "resolution.dx=0.05", "resolution.dx=0.02"};
  const CaseDefinition d = load(o);
  CHECK(d.scheme.preset == "isph2");
  CHECK(d.dx == 0.02);
}

TEST_CASE("the --until time replaces time.end", "[cases][overrides]") {
  CaseOverrides o;
  o.until = 0.05;
  CHECK(load(o).time.end_time == 0.05);
}

TEST_CASE("the effective document records the overrides and reads back", "[cases][overrides]") {
  CaseOverrides o;
  o.scheme_preset = "conventional";
  o.sets = {"resolution.dx=0.02", "solver.type=umfpack"};
  o.until = 0.05;
  const LoadedCase c = loadCaseText(kCase, "case.toml", o);
  CHECK_THAT(c.effective_toml, Catch::Contains("dx = 0.02") && Catch::Contains("--set resolution.dx=0.02") &&
                                   Catch::Contains("preset = \"conventional\"") &&
                                   Catch::Contains("end = 0.05"));
  // Read back without overrides: the same run.
  const CaseDefinition again = loadCaseText(c.effective_toml, "case.toml").definition;
  CHECK(again.dx == 0.02);
  CHECK(again.time.end_time == 0.05);
  CHECK(again.scheme.preset == "conventional");
  CHECK(again.scheme.solver.kind == LinearSolverKind::Umfpack);
  CHECK(again.scheme.ppe.alpha == 0.02);
  CHECK(again.fluid.size() == 1);
}

TEST_CASE("the effective document keeps the case name under another file name", "[cases][overrides]") {
  const LoadedCase c = loadCaseText(kCase, "cases/my_case.toml");
  CHECK(c.definition.name == "my_case");
  CHECK(loadCaseText(c.effective_toml, "out/my_case/case.toml").definition.name == "my_case");
}
