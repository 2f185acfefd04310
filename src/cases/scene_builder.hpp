// Particles of a case: fluid blocks, tank walls with dummy layers, initial conditions.
#pragma once

#include "cases/case_definition.hpp"
#include "particles/particle_set.hpp"

#include <cstddef>
#include <vector>

namespace isph2 {

/// Particle counts per kind, for `isph2 info` and the VTK source.
struct ParticleCounts {
  std::size_t fluid = 0, wall = 0, dummy = 0, piston = 0;
  std::size_t total() const { return fluid + wall + dummy + piston; }
};

ParticleCounts countKinds(const ParticleSet& particles);

/// Builds the initial particle set. Throws std::invalid_argument (naming the key) when the
/// definition yields no fluid particle or places fluid outside the tank.
ParticleSet buildParticles(const CaseDefinition& definition);

/// For every dummy particle, the wall or piston particle whose pressure it takes (index into
/// the set); -1 for other kinds. Computed from positions: the nearest wall or piston particle
/// (a piston's dummies lie behind its face, nearer to it than to the floor); distances by the
/// minimum image in `periodic` directions.
std::vector<std::int64_t> dummyMirrors(const ParticleSet& particles,
                                       const Periodicity& periodic = {});

/// Outward unit normal of every wall particle (towards its dummy layers), 0 for other kinds:
/// the direction of the weighted mean offset to the wall and dummy particles within
/// `radius`. Computed once, from the initial (fixed) walls. In `periodic` directions the
/// offsets are minimum images, so the floor's normal at a periodic flume's seam is the floor's.
std::vector<Vec2> wallNormals(const ParticleSet& particles, double radius,
                              const Periodicity& periodic = {});

} // namespace isph2
