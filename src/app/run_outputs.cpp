// Opening, continuing and writing the output files of `isph2 run` (run_outputs.hpp).
#include "app/run_outputs.hpp"

#include "io/output_continuation.hpp"
#include "solver/observables.hpp"
#include "solver/time_step.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace isph2::app {
namespace {

namespace fs = std::filesystem;

void writeCaseToml(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream toml(dir / "case.toml");
  toml << text;
  if (!toml)
    throw std::runtime_error((dir / "case.toml").string() + ": cannot write");
}

/// Moves a series that cannot be continued out of the way, saying so.
void setAside(const fs::path& file, const std::exception& why) {
  const fs::path damaged = file.string() + ".damaged";
  std::cerr << "isph2: warning: " << file.string() << " cannot be continued (" << why.what()
            << "); moved to " << damaged.string() << ", a new one starts at the checkpoint\n";
  fs::rename(file, damaged);
}

/// Continues a CSV series cut back to last_key; false when it had to start again.
bool continueCsv(CsvWriter& w, const fs::path& file, const std::vector<std::string>& columns,
                 double last_key) {
  if (fs::exists(file)) {
    try {
      truncateCsvAfter(file.string(), columns, last_key);
      w.openAppend(file.string(), columns);
      return true;
    } catch (const std::runtime_error& e) {
      setAside(file, e);
    }
  }
  w.open(file.string(), columns);
  return false;
}

} // namespace

void Outputs::writeParticles(const ParticleSet& state) {
  if (state.step == last_particle_step)
    return; // already there (an output step that is also the last one)
  particles.writeStep(state);
  last_particle_step = state.step;
}

void Outputs::writeCheckpoint(const Simulation& sim) const {
  isph2::writeCheckpoint(checkpointPath().string(),
                         Checkpoint{sim.state(), sim.referenceDensity(), case_toml});
}

void Outputs::close() {
  particles.close();
  diagnostics.close();
  observables.close();
}

Outputs openFreshOutputs(const LoadedCase& c, const std::string& out_dir) {
  Outputs out;
  out.dir = out_dir.empty() ? fs::path("out") / c.definition.name : fs::path(out_dir);
  out.case_toml = c.effective_toml;
  writeCaseToml(out.dir, c.effective_toml);
  out.particles.open((out.dir / "particles.h5").string());
  out.diagnostics.open((out.dir / "diagnostics.csv").string(), diagnosticsColumns());
  out.observables.open((out.dir / "observables.csv").string(),
                       observableColumns(c.definition));
  return out;
}

Outputs openContinuedOutputs(const LoadedCase& c, const fs::path& dir, const ParticleSet& from) {
  Outputs out;
  out.dir = dir;
  out.case_toml = c.effective_toml;
  writeCaseToml(out.dir, c.effective_toml);
  const ParticleSet& s = from;
  const fs::path particles = dir / "particles.h5";
  std::int64_t last_frame = -1;
  if (fs::exists(particles)) {
    try {
      last_frame = truncateH5PartAfter(particles.string(), s.step);
      out.particles.open(particles.string(), H5PartOpenMode::Append);
    } catch (const std::runtime_error& e) {
      setAside(particles, e);
      last_frame = -1;
    }
  }
  if (!out.particles.isOpen())
    out.particles.open(particles.string());
  if (last_frame < 0) // a new series starts with the state it continues from
    out.writeParticles(s);
  else
    out.last_particle_step = last_frame; // the frame the first run stopped at is not doubled
  continueCsv(out.diagnostics, dir / "diagnostics.csv", diagnosticsColumns(),
              static_cast<double>(s.step));
  // Observables are keyed by time; the tolerance absorbs round-off in the accumulated time
  // (half a fixed step; adaptive steps land on their output times).
  const double tolerance =
      c.definition.time.adaptive ? timeTolerance(c.definition, std::max(s.time, 1.0)) : 0.5 * s.dt;
  if (!continueCsv(out.observables, dir / "observables.csv", observableColumns(c.definition),
                   s.time + tolerance))
    out.observables.writeRow(observe(c.definition, s));
  return out;
}

} // namespace isph2::app
