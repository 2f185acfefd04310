// The piston wave maker: the Goring motion against its defining equations, the table
// motion, and the hook that moves the piston particles.
#include "operators/geometry.hpp"
#include "operators/sph2_operators.hpp"
#include "physics/piston.hpp"
#include "pressure/ppe.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace isph2;

namespace {

GoringMotion paperWave() {
  GoringMotion g;
  g.wave_height = 0.04;
  g.depth = 0.2;
  g.gravity = 9.81;
  return g;
}

} // namespace

TEST_CASE("Goring: k, c, lambda, stroke and duration from H and h", "[piston]") {
  const GoringMotion g = paperWave();
  CHECK(g.k() == Approx(std::sqrt(3.0 * 0.04 / (4.0 * 0.008))));
  CHECK(g.celerity() == Approx(std::sqrt(9.81 * 0.24)));
  CHECK(g.lambda() == Approx(3.8 / g.k()));
  CHECK(g.stroke() == Approx(2.0 * 0.04 / (g.k() * 0.2)));
  CHECK(g.stroke() == Approx(0.2066).margin(1e-4));
  CHECK(g.duration() == Approx(2.692).margin(1e-3));
}

TEST_CASE("Goring: X(t) solves X = (H/(k h)) [tanh(k (c t - X - lambda)) + tanh(k lambda)] to "
          "1e-10",
          "[piston]") {
  for (double ratio : {0.05, 0.2, 0.5}) {
    GoringMotion g = paperWave();
    g.wave_height = ratio * g.depth;
    const double a = g.wave_height / (g.k() * g.depth);
    double previous = -1.0;
    for (int i = 0; i <= 1000; ++i) {
      const double t = g.duration() * i / 1000.0;
      const double X = g.position(t);
      const double rhs =
          a * (std::tanh(g.k() * (g.celerity() * t - X - g.lambda())) + std::tanh(g.k_lambda));
      INFO("H/h = " << ratio << ", t = " << t);
      CHECK(std::abs(X - rhs) < 1e-10);
      CHECK(X >= previous); // the paddle only moves forward
      previous = X;
    }
    // Starts at 0 and stops at the stroke S tanh(k lambda), standing still after.
    CHECK(g.position(0.0) == 0.0);
    CHECK(g.position(g.duration()) == Approx(g.stroke() * std::tanh(g.k_lambda)).epsilon(1e-10));
    CHECK(g.position(2.0 * g.duration()) == g.position(g.duration()));
    CHECK(g.velocity(2.0 * g.duration()) == 0.0);
    CHECK(g.velocity(-1.0) == 0.0);
  }
}

TEST_CASE("Goring: the velocity is dX/dt and equals c eta / (h + eta)", "[piston]") {
  const GoringMotion g = paperWave();
  double peak = 0.0;
  for (double t = 0.05; t < g.duration() - 0.05; t += 0.05) {
    const double e = 1e-6;
    const double numerical = (g.position(t + e) - g.position(t - e)) / (2.0 * e);
    INFO("t = " << t);
    CHECK(g.velocity(t) == Approx(numerical).epsilon(1e-6));
    // At the paddle (x = X) the wave height is the one the paddle law is written with.
    const double eta = g.elevation(g.position(t), t);
    CHECK(g.velocity(t) == Approx(g.celerity() * eta / (g.depth + eta)).epsilon(1e-12));
    peak = std::max(peak, g.velocity(t));
  }
  // Fastest under the crest, mid-stroke (chi = 0): c H / (h + H).
  CHECK(g.velocity(0.5 * g.duration()) == Approx(g.celerity() * 0.04 / 0.24).epsilon(1e-9));
  CHECK(peak <= g.velocity(0.5 * g.duration()));
  CHECK(g.position(0.5 * g.duration()) ==
        Approx(0.5 * g.stroke() * std::tanh(g.k_lambda)).epsilon(1e-9));
}

TEST_CASE("a table motion interpolates linearly, its velocity is the segment's slope", "[piston]") {
  WaveMaker wm;
  TableMotion t;
  t.time = {0.0, 1.0, 3.0};
  t.position = {0.2, 0.3, 0.1};
  wm.motion = t;
  wm.start = 1.0;
  CHECK(wm.position(0.0) == 0.0); // before the start: at rest where the table begins
  CHECK(wm.velocity(0.5) == 0.0);
  CHECK(wm.position(1.5) == Approx(0.05));
  CHECK(wm.velocity(1.5) == Approx(0.1));
  CHECK(wm.position(3.0) == Approx(0.0));
  CHECK(wm.velocity(3.0) == Approx(-0.1));
  CHECK(wm.position(10.0) == Approx(-0.1));
  CHECK(wm.velocity(10.0) == 0.0);
}

TEST_CASE("movePiston moves the piston and its dummies, by X(t + dt) - X(t), with velocity "
          "X'(t + dt), nothing else",
          "[piston]") {
  ParticleSet p;
  p.add(Vec2(-0.01, 0.05), Kind::Piston, 1.0, 1000.0);
  p.add(Vec2(0.01, 0.05), Kind::Fluid, 1.0, 1000.0);
  p.add(Vec2(0.01, -0.01), Kind::Wall, 1.0, 1000.0);
  p.add(Vec2(-0.03, 0.05), Kind::Dummy, 1.0, 1000.0); // behind the piston
  p.add(Vec2(0.01, -0.03), Kind::Dummy, 1.0, 1000.0); // under the floor
  const std::vector<std::int64_t> mirror = {-1, -1, -1, 0, 2};
  WaveMaker wm;
  wm.motion = paperWave();
  const GoringMotion& g = *wm.goring();
  p.time = 1.0;
  movePiston(wm, 0.01, mirror, p);
  const double shift = g.position(1.01) - g.position(1.0);
  REQUIRE(shift > 0.0);
  for (std::size_t i : {0u, 3u}) {
    INFO("particle " << i);
    CHECK(p.velocity[i].x() == Approx(g.velocity(1.01)));
    CHECK(p.velocity[i].y() == 0.0);
  }
  CHECK(p.position[0].x() == Approx(-0.01 + shift).epsilon(1e-12));
  CHECK(p.position[3].x() == Approx(-0.03 + shift).epsilon(1e-12));
  CHECK(p.position[1] == Vec2(0.01, 0.05));
  CHECK(p.velocity[1] == Vec2::Zero());
  CHECK(p.position[2] == Vec2(0.01, -0.01));
  CHECK(p.position[4] == Vec2(0.01, -0.03));
  CHECK(p.velocity[4] == Vec2::Zero());
  // No wave maker: nothing moves.
  const ParticleSet before = p;
  movePiston(std::nullopt, 0.01, mirror, p);
  CHECK(p.position == before.position);
}

TEST_CASE("a moving wall's PPE row takes its acceleration: p_w = sum a (p_f + rho (g - a_w) . "
          "(r_w - r_f))",
          "[piston]") {
  // A column of piston particles at x = -dx/2 beside a block of fluid, no gravity: the wall
  // rows' right-hand side is then rho a_w . sum a_wf (r_f - r_w) alone.
  const double dx = 0.01, rho = 1000.0, dt = 0.01;
  std::vector<Vec2> r;
  std::vector<Kind> kind;
  for (int j = 0; j < 8; ++j) {
    r.emplace_back(-0.5 * dx, (j + 0.5) * dx);
    kind.push_back(Kind::Piston);
    for (int i = 0; i < 8; ++i) {
      r.emplace_back((i + 0.5) * dx, (j + 0.5) * dx);
      kind.push_back(Kind::Fluid);
    }
  }
  // A wall particle far from the fluid: p = 0 there, so the system has a Dirichlet condition
  // and its right-hand side is not shifted to zero mean (ppe.hpp, periodic boxes).
  r.emplace_back(1.0, 1.0);
  kind.push_back(Kind::Wall);
  const std::vector<double> volume(r.size(), dx * dx);
  const Geometry g = buildGeometry(r, volume, makeKernel("wendland_c2", 1.3 * dx));
  const PpeStencil stencil = ppeStencilMorris(g);
  const std::vector<std::uint8_t> surface(r.size(), 0);
  const std::vector<std::int64_t> mirror(r.size(), -1);
  std::vector<Vec2> v(r.size(), Vec2::Zero()), before(r.size(), Vec2::Zero()), normal(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    normal[i] = kind[i] == Kind::Piston ? Vec2(-1.0, 0.0) : Vec2::Zero();
    if (kind[i] == Kind::Piston)
      v[i] = Vec2(0.02, 0.0); // from rest to 0.02 m/s in dt: a_w = 2 m/s^2 in +x
  }
  PpeInputs in{kind, surface, mirror, r, std::nullopt, rho, v, normal, dt, {}, {}, {}};
  const std::vector<double> source(r.size(), 0.0);
  PpeSystem at_rest, accelerating;
  assemblePpe(g, stencil, in, source, at_rest);
  in.previous_velocity = before;
  assemblePpe(g, stencil, in, source, accelerating);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (kind[i] != Kind::Piston)
      continue;
    double weight = 0.0, lever = 0.0; // sum w_wf, sum w_wf (x_f - x_w)
    for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k)
      if (kind[g.neighbours.indices[k]] == Kind::Fluid) {
        weight += g.w_ij[k];
        lever += g.w_ij[k] * g.r_ij[k].x();
      }
    const auto row = at_rest.row_of[i];
    REQUIRE(row >= 0);
    CHECK(at_rest.b[row] == 0.0);
    // An accelerating paddle pushes: its pressure exceeds the fluid's by rho a_w d.
    CHECK(accelerating.b[row] == Approx(rho * 2.0 * lever / weight).epsilon(1e-12));
    CHECK(accelerating.b[row] > 0.0);
    ++checked;
  }
  CHECK(checked == 8);
}
