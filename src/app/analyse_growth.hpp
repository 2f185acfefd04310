// isph2 analyse --growth: twin runs of the full step, a power iteration on its
// linearisation with the position coupling the frozen projection leaves out.
#pragma once

#include "cases/case_definition.hpp"
#include "solver/simulation.hpp"

namespace isph2::app {

/// Twin runs from `base`'s state, one with its fluid velocities perturbed by `size` [m/s]
/// per component (random directions), for `steps` steps: prints the growth of their
/// difference and where it lives at the end.
void perturbationGrowth(const CaseDefinition& def, const Simulation& base, int steps, double size);

} // namespace isph2::app
