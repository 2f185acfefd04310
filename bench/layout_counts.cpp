// The sizes that set a step's memory traffic, counted on a run's last state (its
// checkpoint) rather than guessed from the kernel support: particles by kind, neighbour
// pairs (the solver's own search, the case's kernel support) and the PPE's rows and
// non-zeros. bench/bandwidth.py turns them into bytes per phase.
//
//   isph2_bench_layout_counts CHECKPOINT.h5
//
// Prints "key=value" lines. The PPE is the solver's own (pressure/ppe.cpp assemblePpe on the
// checkpoint's particles and free-surface flags; its sparsity does not depend on the stencil's
// values, so the Morris stencil stands in for SPH(2)'s).
#include "cases/case_loader.hpp"
#include "cases/scene_builder.hpp"
#include "io/checkpoint.hpp"
#include "kernels/kernels.hpp"
#include "neighbours/neighbour_list.hpp"
#include "operators/sph2_operators.hpp"
#include "operators/geometry.hpp"
#include "pressure/ppe.hpp"

#include <cstdio>
#include <exception>
#include <vector>

using namespace isph2;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: isph2_bench_layout_counts CHECKPOINT.h5\n");
    return 2;
  }
  try {
    const Checkpoint c = readCheckpoint(argv[1]);
    const ParticleSet& p = c.state;
    const CaseDefinition def = loadCaseText(c.case_toml, argv[1]).definition;
    const Kernel kernel = makeKernel(def.scheme.kernel, def.scheme.h_over_dx * def.dx);
    const double support = kernelSupport(kernel);
    const NeighbourList nl = findNeighbours(p.position, support);
    // The Verlet list's candidates (src/neighbours/neighbour_cache.hpp, skin 0.3), which
    // the neighbours phase filters every call.
    const std::size_t candidates = findNeighbours(p.position, 1.3 * support).pairCount();
    const std::size_t n = p.size();
    std::size_t count[4] = {0, 0, 0, 0}, surface = 0, fluid_pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ++count[static_cast<int>(p.kind[i])];
      const bool fluid = p.kind[i] == Kind::Fluid;
      surface += fluid && p.free_surface[i];
      fluid_pairs += fluid ? nl.row(i).size() : 0;
    }
    const Geometry g = buildGeometry(p.position, p.volume, nl, kernel, def.scheme.geometry);
    const std::vector<std::int64_t> mirror = dummyMirrors(p);
    PpeInputs in;
    in.kind = p.kind;
    in.free_surface = p.free_surface;
    in.mirror = mirror;
    in.position = p.position;
    in.gravity = def.physics.gravity;
    in.density = def.physics.density; // no velocities: no approach or piston terms
    PpeSystem ppe;
    assemblePpe(g, ppeStencilMorris(g, def.scheme.sph2.eta2_factor), in,
                std::vector<double>(n, 0.0), ppe);
    std::size_t row_pairs = 0;
    for (std::uint32_t i : ppe.particle_of)
      row_pairs += nl.row(i).size();
    const auto rows = static_cast<std::size_t>(ppe.A.rows());
    const auto nonzeros = static_cast<std::size_t>(ppe.A.nonZeros());
    std::printf("time=%.9g\nsupport=%.9g\nparticles=%zu\nfluid=%zu\nwall=%zu\ndummy=%zu\n"
                "piston=%zu\nsurface=%zu\npairs=%zu\nfluid_pairs=%zu\nppe_rows=%zu\n"
                "candidate_pairs=%zu\nppe_row_pairs=%zu\nppe_nonzeros=%zu\n",
                p.time, support, n, count[0], count[1], count[2], count[3], surface,
                nl.pairCount(), fluid_pairs, rows, candidates, row_pairs, nonzeros);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isph2_bench_layout_counts: %s\n", e.what());
    return 1;
  }
  return 0;
}
