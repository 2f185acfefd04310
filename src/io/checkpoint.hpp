// Checkpoints: everything a run needs to continue bit for bit (ARCHITECTURE.md section 5).
//
// One HDF5 file in the H5Part layout of io/h5part_layout.hpp with exactly one step group,
// "Step#0", holding every field of the ParticleSet in full precision (doubles as IEEE
// binary64, kind as int32, free_surface as uint8) and the step, time and dt attributes; plus
// at the root:
//   isph2_checkpoint_version  int32 attribute (kCheckpointVersion)
//   reference_density         double attribute: Simulation::referenceDensity() of the run
//   case_toml                 uint8 dataset: the effective case text (case.toml) of the run
//   complete                  int32 attribute = 1, written last
// ParaView's H5PartReader opens a checkpoint as a one-step particle file.
//
// writeCheckpoint is atomic: it writes "<path>.tmp", closes it, fsyncs it, renames it over
// <path> and fsyncs the directory, so a crash or SIGKILL at any moment leaves either the
// previous checkpoint or the new one at <path>, complete.
#pragma once

#include "particles/particle_set.hpp"

#include <string>

namespace isph2 {

inline constexpr int kCheckpointVersion = 1;

struct Checkpoint {
  ParticleSet state; ///< with state.step, state.time and state.dt
  double reference_density = 0.0;
  std::string case_toml; ///< the effective case text the run was started with
};

/// Writes c to path atomically (see above). Throws std::runtime_error naming the file and
/// the failing call; <path> is then unchanged.
void writeCheckpoint(const std::string& path, const Checkpoint& c);

/// Reads a checkpoint. Throws std::runtime_error naming the file and what is missing or
/// wrong (not HDF5, not a checkpoint, another version, incomplete, arrays of unequal size).
Checkpoint readCheckpoint(const std::string& path);

} // namespace isph2
