// The files of `isph2 run` in its output directory: case.toml, particles.h5,
// diagnostics.csv, observables.csv and checkpoint.h5. A fresh run creates them; a restart
// continues them from the checkpoint (see openContinuedOutputs).
#pragma once

#include "cases/case_loader.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/h5part_writer.hpp"
#include "solver/simulation.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace isph2::app {

struct Outputs {
  std::filesystem::path dir;
  H5PartWriter particles;
  CsvWriter diagnostics, observables;
  std::int64_t last_particle_step = -1;
  std::string case_toml; ///< the effective case text, stored in every checkpoint

  /// Appends the state to particles.h5 unless that step is already the last one there.
  void writeParticles(const ParticleSet& state);
  /// Writes dir/checkpoint.h5 atomically from the simulation's current state.
  void writeCheckpoint(const Simulation& sim) const;
  std::filesystem::path checkpointPath() const { return dir / "checkpoint.h5"; }
  void close();
};

/// A fresh run: creates dir (default out/<case name>), writes case.toml, and creates the
/// time series (truncating old ones).
Outputs openFreshOutputs(const LoadedCase& c, const std::string& out_dir);

/// A restart from a checkpoint state `from` at step S, time T: writes case.toml, then continues
/// each time series that exists in dir, cut back to S / T (io/output_continuation.hpp), so that it
/// ends up as an uninterrupted run's; a series that is missing, or damaged beyond reading
/// (it is renamed "<name>.damaged"), starts again at the checkpoint's state.
Outputs openContinuedOutputs(const LoadedCase& c, const std::filesystem::path& dir,
                             const ParticleSet& from);

} // namespace isph2::app
