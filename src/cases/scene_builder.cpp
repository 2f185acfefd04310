#include "cases/scene_builder.hpp"

#include "kernels/kernels.hpp"
#include "neighbours/neighbour_list.hpp"
#include "cases/initial_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace isph2 {

ParticleCounts countKinds(const ParticleSet& particles) {
  ParticleCounts c;
  for (Kind k : particles.kind) {
    c.fluid += k == Kind::Fluid;
    c.wall += k == Kind::Wall;
    c.dummy += k == Kind::Dummy;
    c.piston += k == Kind::Piston;
  }
  return c;
}

namespace {

int cellsIn(double length, double dx) { return static_cast<int>(std::lround(length / dx)); }

/// Uniform in [-1, 1) from the top 53 bits of a 64-bit Mersenne twister: unlike
/// std::uniform_real_distribution, the same on every standard library.
double symmetricUnit(std::mt19937_64& rng) {
  return 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0;
}

void addFluidBlocks(const CaseDefinition& def, ParticleSet& p) {
  const double rho = def.physics.density, m = rho * def.dx * def.dx;
  const double amplitude = def.initial.disorder * def.dx;
  std::mt19937_64 rng(static_cast<std::uint64_t>(def.initial.seed));
  for (const FluidBlock& b : def.fluid) {
    const int nx = cellsIn(b.size.x(), def.dx), ny = cellsIn(b.size.y(), def.dx);
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        Vec2 r = b.origin + def.dx * Vec2(i + 0.5, j + 0.5);
        if (amplitude > 0.0) // no draw at all for a lattice: old cases stay bit for bit
          r = def.periodic.wrap(r + amplitude * Vec2(symmetricUnit(rng), symmetricUnit(rng)));
        p.add(r, Kind::Fluid, m, rho);
      }
  }
}

/// Layers outside the fluid region: layer 0 is the wall (PPE unknowns), the others dummy
/// particles. ceil(support / dx) layers let a wall particle's support be filled too.
/// A wave maker replaces the left wall above the floor by a piston: its layer 0 are piston
/// particles (PPE unknowns like wall particles), its other layers dummies that mirror them
/// (dummyMirrors) and move with them (movePiston); the floor runs on under it. A tank that is
/// periodic in x (a periodic flume) has no side walls: the floor's row closes on itself.
void addTank(const CaseDefinition& def, ParticleSet& p) {
  const Tank& tank = *def.tank;
  const double support = kernelSupport(makeKernel(def.scheme.kernel, def.scheme.h_over_dx * def.dx));
  const int layers = static_cast<int>(std::ceil(support / def.dx - 1e-9));
  const int nx = cellsIn(tank.width, def.dx), ny = cellsIn(tank.height, def.dx);
  const double rho = def.physics.density, m = rho * def.dx * def.dx;
  const int side_layers = def.periodic.x ? 0 : layers; // a periodic flume: the floor only
  for (int i = -side_layers; i < nx + side_layers; ++i)
    for (int j = -layers; j < ny; ++j) {
      const int layer_x = i < 0 ? -i - 1 : (i >= nx ? i - nx : -1);
      const int layer_y = j < 0 ? -j - 1 : -1;
      const int layer = std::max(layer_x, layer_y);
      if (layer < 0)
        continue; // inside the tank
      const bool piston = def.wave_maker && i < 0 && j >= 0;
      const Kind kind = layer > 0 ? Kind::Dummy : (piston ? Kind::Piston : Kind::Wall);
      p.add(def.dx * Vec2(i + 0.5, j + 0.5), kind, m, rho);
    }
}

void checkFluidInsideTank(const CaseDefinition& def, const ParticleSet& p) {
  if (!def.tank)
    return;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid)
      continue;
    const Vec2& r = p.position[i];
    if (r.x() < 0.0 || r.x() > def.tank->width || r.y() < 0.0)
      throw std::invalid_argument("geometry.fluid: a fluid particle at (" + std::to_string(r.x()) +
                                  ", " + std::to_string(r.y()) + ") lies outside the tank");
  }
}

} // namespace

ParticleSet buildParticles(const CaseDefinition& def) {
  def.validate();
  ParticleSet p;
  addFluidBlocks(def, p);
  if (countKinds(p).fluid == 0)
    throw std::invalid_argument("geometry.fluid: the fluid blocks hold no particle at dx = " +
                                std::to_string(def.dx));
  checkFluidInsideTank(def, p);
  if (def.tank)
    addTank(def, p);
  setInitialFields(def, p);
  p.dt = def.time.dt;
  p.checkConsistent();
  return p;
}

std::vector<std::int64_t> dummyMirrors(const ParticleSet& p, const Periodicity& periodic) {
  std::vector<std::int64_t> mirror(p.size(), -1);
  std::vector<Vec2> boundary;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != Kind::Fluid) {
      boundary.push_back(p.position[i]);
      index.push_back(i);
    }
  if (boundary.empty())
    return mirror;
  // A dummy's wall particle lies within a few spacings: search a generous radius once.
  double spacing = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.volume[i] > 0.0)
      spacing = std::min(spacing, std::sqrt(p.volume[i]));
  const NeighbourList nl = findNeighbours(boundary, 6.0 * spacing, periodic);
  for (std::size_t a = 0; a < boundary.size(); ++a) {
    if (p.kind[index[a]] != Kind::Dummy)
      continue;
    double best = std::numeric_limits<double>::max();
    for (std::uint32_t b : nl.row(a)) {
      const double d = periodic.minimumImage(boundary[b] - boundary[a]).squaredNorm();
      const bool mirrorable = p.kind[index[b]] == Kind::Wall || p.kind[index[b]] == Kind::Piston;
      if (mirrorable && d < best) {
        best = d;
        mirror[index[a]] = static_cast<std::int64_t>(index[b]);
      }
    }
  }
  return mirror;
}

std::vector<Vec2> wallNormals(const ParticleSet& p, double radius, const Periodicity& periodic) {
  std::vector<Vec2> normal(p.size(), Vec2::Zero());
  const NeighbourList nl = findNeighbours(p.position, radius, periodic);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Wall && p.kind[i] != Kind::Piston)
      continue;
    // Fluid lies on one side of a wall, its dummy layers on the other: the boundary
    // particles' mean offset points away from the fluid.
    Vec2 sum = Vec2::Zero();
    for (std::uint32_t j : nl.row(i))
      if (p.kind[j] != Kind::Fluid) {
        const Vec2 offset = periodic.minimumImage(p.position[j] - p.position[i]);
        sum += (1.0 - offset.norm() / radius) * offset;
      }
    if (sum.norm() > 0.0)
      normal[i] = sum.normalized();
  }
  return normal;
}

} // namespace isph2
