// caseDifferences: what a restart compares between the checkpoint's case and the one given.
#include "cases/case_diff.hpp"
#include "cases/case_loader.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace isph2;

namespace {

const std::string kCase = R"(
[case]
name = "diff"
[geometry]
tank = { width = 1.0, height = 0.5 }
fluid = [{ origin = [0.0, 0.0], size = [0.2, 0.2] }]
[resolution]
dx = 0.01
[time]
dt = 5e-4
end = 0.1
)";

std::string effective(const std::vector<std::string>& sets) {
  CaseOverrides o;
  o.sets = sets;
  return loadCaseText(kCase, "diff.toml", o).effective_toml;
}

} // namespace

TEST_CASE("the same case, or one changed only in time.end and [output], has no difference",
          "[cases][restart]") {
  CHECK(caseDifferences(effective({}), effective({})).empty());
  CHECK(caseDifferences(effective({}),
                        effective({"time.end=3.0", "output.interval=0.5",
                                   "output.checkpoint_interval=0", "case.description=\"longer\""}))
            .empty());
}

TEST_CASE("each changed, added or removed key is one line with both values", "[cases][restart]") {
  const auto d = caseDifferences(effective({"physics.viscosity=1e-6"}),
                                 effective({"resolution.dx=0.02", "scheme.preset=conventional"}));
  REQUIRE(d.size() == 3);
  CHECK(d[0] == "resolution.dx = 0.02 (checkpoint: 0.01)");
  CHECK(d[1] == "scheme.preset = \"conventional\" added (not in the checkpoint's case)");
  CHECK(d[2] == "physics.viscosity removed (checkpoint: 1e-06)");
  const auto blocks = caseDifferences(
      effective({}), effective({"geometry.fluid=[{origin=[0.0,0.0],size=[0.3,0.2]}]"}));
  REQUIRE(blocks.size() == 1);
  CHECK(blocks[0].find("geometry.fluid = [{ origin = [0.0, 0.0], size = [0.3, 0.2] }]") == 0);
}

TEST_CASE("a checkpoint case text that does not parse is a difference", "[cases][restart]") {
  const auto d = caseDifferences("dx = = 1", effective({}));
  REQUIRE(d.size() == 1);
  CHECK(d[0].find("checkpoint's case text does not parse") != std::string::npos);
}
