// isph2 run, as named phases: load the case, prepare the output directory, build the
// simulation, run the loop (writing outputs as they fall due), finish.
#include "app/commands.hpp"
#include "app/progress.hpp"

#include "cases/scene_builder.hpp"
#include "io/csv_writer.hpp"
#include "io/h5part_writer.hpp"
#include "solver/observables.hpp"
#include "solver/simulation.hpp"

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace isph2::app {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void onSigint(int) {
  g_interrupted = 1;
  std::signal(SIGINT, SIG_DFL); // a second Ctrl-C ends the process at once
}

/// Output falls due on a grid of simulated times k * interval (0: every step). The half-step
/// tolerance absorbs round-off in the accumulated time.
class Schedule {
public:
  Schedule(double interval, double dt) : interval_(interval), tolerance_(0.5 * dt) {}
  bool due(double time) {
    if (interval_ <= 0)
      return true;
    const auto k = static_cast<std::int64_t>(std::floor((time + tolerance_) / interval_));
    if (k <= last_)
      return false;
    last_ = k;
    return true;
  }

private:
  double interval_, tolerance_;
  std::int64_t last_ = 0; // k = 0 is the initial state, written before the loop
};

/// The four output files of a run.
struct Outputs {
  fs::path dir;
  H5PartWriter particles;
  CsvWriter diagnostics, observables;
  std::int64_t last_particle_step = -1;

  void writeParticles(const ParticleSet& state) {
    if (state.step == last_particle_step)
      return; // already there (an output step that is also the last one)
    particles.writeStep(state);
    last_particle_step = state.step;
  }
  void close() {
    particles.close();
    diagnostics.close();
    observables.close();
  }
};

Outputs openOutputs(const LoadedCase& c, const std::string& out_dir) {
  Outputs out;
  out.dir = out_dir.empty() ? fs::path("out") / c.definition.name : fs::path(out_dir);
  fs::create_directories(out.dir);
  std::ofstream toml(out.dir / "case.toml");
  toml << c.effective_toml;
  if (!toml)
    throw std::runtime_error((out.dir / "case.toml").string() + ": cannot write");
  out.particles.open((out.dir / "particles.h5").string());
  out.diagnostics.open((out.dir / "diagnostics.csv").string(), diagnosticsColumns());
  out.observables.open((out.dir / "observables.csv").string(),
                       observableColumns(c.definition));
  return out;
}

void reportFailure(const NumericalFailure& f, const Simulation& sim, Outputs& out) {
  std::cerr << "isph2: " << f.what() << "\n";
  const ParticleSet& good = sim.state();
  out.writeParticles(good);
  std::cerr << "isph2: the last good state (step " << good.step << ", t = " << good.time
            << " s) is in " << (out.dir / "particles.h5").string() << "\n";
}

/// Steps until end_time or SIGINT; returns the exit code.
int runLoop(Simulation& sim, Outputs& out) {
  const CaseDefinition& def = sim.definition();
  const double end = def.time.end_time;
  Schedule particle_schedule(def.output.interval, def.time.dt);
  Schedule diagnostics_schedule(def.output.diagnostics_interval, def.time.dt);
  Progress progress(sim.state().time, end, isatty(fileno(stderr)) != 0);
  while (sim.state().time < end - 0.5 * def.time.dt) {
    if (g_interrupted) {
      progress.finish(sim.state().time, sim.state().step);
      out.writeParticles(sim.state());
      std::cerr << "isph2: interrupted; the state at step " << sim.state().step << ", t = "
                << sim.state().time << " s is in " << (out.dir / "particles.h5").string() << "\n";
      return exitcode::interrupted;
    }
    try {
      sim.step();
    } catch (const NumericalFailure& f) {
      progress.abandon();
      reportFailure(f, sim, out);
      return exitcode::numerical_failure;
    }
    const ParticleSet& state = sim.state();
    if (diagnostics_schedule.due(state.time)) {
      out.diagnostics.writeRow(diagnosticsRow(sim.diagnostics()));
      out.observables.writeRow(observe(def, state));
    }
    if (particle_schedule.due(state.time))
      out.writeParticles(state);
    progress.update(state.time, state.step);
  }
  progress.finish(sim.state().time, sim.state().step);
  return exitcode::success;
}

} // namespace

int runCommand(const CaseArguments& args, const std::string& out_dir) {
  const LoadedCase c = loadCaseFile(args.case_path, args.overrides);
  ParticleSet initial = buildParticles(c.definition);
  Simulation sim(c.definition, std::move(initial));
  Outputs out = openOutputs(c, out_dir);
  std::cerr << "isph2: " << c.definition.name << " (" << c.definition.scheme.preset << "), "
            << sim.state().size() << " particles, dt = " << c.definition.time.dt
            << " s, to t = " << c.definition.time.end_time << " s -> " << out.dir.string()
            << "\n";
  out.writeParticles(sim.state());
  out.observables.writeRow(observe(c.definition, sim.state()));

  g_interrupted = 0;
  std::signal(SIGINT, onSigint);
  const int code = runLoop(sim, out);
  std::signal(SIGINT, SIG_DFL);

  if (code == exitcode::success)
    out.writeParticles(sim.state()); // the final state, unless it was an output step
  out.close();
  return code;
}

} // namespace isph2::app
