// hypre's BoomerAMG (algebraic multigrid) as the preconditioner of hypre's GMRES or BiCGSTAB,
// for the non-symmetric PPE. Built only when CMake found hypre (ISPH2_HAVE_HYPRE).
#pragma once

#include "pressure/linear_solver.hpp"

#include <memory>

namespace isph2 {

/// kind must be GmresAmg or BicgstabAmg. Starts MPI (as a singleton, no mpirun) and hypre
/// on first use unless the program already did; both are finalised at exit.
std::unique_ptr<LinearSolver> makeHypreSolver(const LinearSolverSettings& settings);

} // namespace isph2
