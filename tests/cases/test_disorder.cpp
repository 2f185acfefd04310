// [initial] disorder: fluid particles start off the lattice by up to +-disorder dx, from a
// seeded generator; walls stay put; 0 is the lattice itself.
#include "cases/case_loader.hpp"
#include "cases/scene_builder.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace isph2;

namespace {

const std::string kTank = R"(
[geometry]
tank = { width = 0.4, height = 0.4 }
fluid = [{ origin = [0.0, 0.0], size = [0.4, 0.2] }]
[resolution]
dx = 0.02
[physics]
gravity = [0.0, -9.81]
[time]
dt = 1e-3
)";

ParticleSet particlesWith(const std::string& initial) {
  return buildParticles(loadCaseText(kTank + "[initial]\n" + initial, "disorder.toml").definition);
}

} // namespace

TEST_CASE("disorder moves fluid particles within +-disorder dx, walls not at all",
          "[cases][disorder]") {
  const ParticleSet lattice = particlesWith("disorder = 0.0\n");
  const ParticleSet none = buildParticles(loadCaseText(kTank, "disorder.toml").definition);
  CHECK(lattice.position == none.position); // 0 is exactly the lattice of a case without it

  const ParticleSet moved = particlesWith("disorder = 0.25\n");
  REQUIRE(moved.size() == lattice.size());
  double largest = 0.0, sum = 0.0;
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const Vec2 d = (moved.position[i] - lattice.position[i]) / 0.02;
    if (moved.kind[i] != Kind::Fluid) {
      CHECK(d.isZero(0.0));
      continue;
    }
    ++fluid;
    CHECK(d.cwiseAbs().maxCoeff() <= 0.25);
    largest = std::max(largest, d.cwiseAbs().maxCoeff());
    sum += d.x() + d.y();
  }
  REQUIRE(fluid == 200);
  CHECK(largest > 0.23);                       // the range is used (400 draws)
  CHECK(std::abs(sum / (2.0 * fluid)) < 0.03); // and centred: standard error 0.007
}

TEST_CASE("the same seed gives the same particles, another seed others", "[cases][disorder]") {
  const ParticleSet a = particlesWith("disorder = 0.1\nseed = 7\n");
  const ParticleSet b = particlesWith("disorder = 0.1\nseed = 7\n");
  const ParticleSet c = particlesWith("disorder = 0.1\nseed = 8\n");
  CHECK(a.position == b.position);
  CHECK(a.position != c.position);
}
