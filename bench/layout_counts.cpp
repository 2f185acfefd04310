// The sizes that set a step's memory traffic, counted on a run's last state (its
// checkpoint) rather than guessed from the kernel support: particles by kind, neighbour
// pairs (the solver's own search, the case's kernel support) and the PPE's rows and
// non-zeros. bench/bandwidth.py turns them into bytes per phase.
//
//   isph2_bench_layout_counts CHECKPOINT.h5
//
// Prints "key=value" lines. The PPE is counted as src/pressure/ppe.cpp builds it: a row per
// fluid particle off the free surface and per wall/piston particle with fluid in its
// support; a fluid row holds its unknown neighbours (a dummy counts as the wall particle
// whose pressure it takes, duplicates merged) and the diagonal, a wall row its unknown fluid
// neighbours and the diagonal.
#include "cases/case_loader.hpp"
#include "cases/scene_builder.hpp"
#include "io/checkpoint.hpp"
#include "kernels/kernels.hpp"
#include "neighbours/neighbour_list.hpp"

#include <algorithm>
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
    const double support =
        kernelSupport(makeKernel(def.scheme.kernel, def.scheme.h_over_dx * def.dx));
    const NeighbourList nl = findNeighbours(p.position, support);
    // The Verlet list's candidates (src/neighbours/neighbour_cache.hpp, skin 0.3), which
    // the neighbours phase filters every call.
    const std::size_t candidates = findNeighbours(p.position, 1.3 * support).pairCount();
    const std::vector<std::int64_t> mirror = dummyMirrors(p);
    const std::size_t n = p.size();

    std::size_t count[4] = {0, 0, 0, 0}, surface = 0, fluid_pairs = 0;
    std::vector<char> unknown(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      ++count[static_cast<int>(p.kind[i])];
      const bool fluid = p.kind[i] == Kind::Fluid;
      surface += fluid && p.free_surface[i];
      fluid_pairs += fluid ? nl.row(i).size() : 0;
      if (fluid)
        unknown[i] = !p.free_surface[i];
      else if (p.kind[i] == Kind::Wall || p.kind[i] == Kind::Piston)
        for (std::uint32_t j : nl.row(i))
          unknown[i] = unknown[i] || p.kind[j] == Kind::Fluid;
    }
    std::size_t rows = 0, row_pairs = 0, nonzeros = 0;
    std::vector<std::int64_t> columns;
    for (std::size_t i = 0; i < n; ++i) {
      if (!unknown[i])
        continue;
      columns.clear();
      const bool fluid_row = p.kind[i] == Kind::Fluid;
      for (std::uint32_t j : nl.row(i)) {
        std::int64_t target = j;
        if (fluid_row && p.kind[j] == Kind::Dummy)
          target = mirror[j];
        else if (!fluid_row && p.kind[j] != Kind::Fluid)
          continue;
        if (target >= 0 && unknown[static_cast<std::size_t>(target)])
          columns.push_back(target);
      }
      std::sort(columns.begin(), columns.end());
      ++rows;
      row_pairs += nl.row(i).size();
      nonzeros += static_cast<std::size_t>(std::unique(columns.begin(), columns.end()) -
                                           columns.begin()) + 1; // + the diagonal
    }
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
