// isph2 run, as named phases: load the case, start fresh or from a checkpoint, open (or
// continue) the outputs, run the loop (writing outputs and checkpoints as they fall due,
// stopping at SIGINT/SIGTERM between steps), finish with a checkpoint.
#include "app/commands.hpp"
#include "app/progress.hpp"
#include "app/restart.hpp"
#include "app/run_outputs.hpp"

#include "cases/scene_builder.hpp"
#include "solver/observables.hpp"
#include "solver/simulation.hpp"
#include "solver/time_step.hpp"

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

namespace isph2::app {
namespace {

namespace fs = std::filesystem;

/// The signal that asked the run to stop (0: none). The handler only sets it: the loop
/// checks it between steps and does the I/O (a checkpoint) outside the handler.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void onStopSignal(int signal) {
  g_stop_signal = signal;
  std::signal(signal, SIG_DFL); // a second Ctrl-C (or SIGTERM) ends the process at once
}

/// Installs the handlers for its lifetime.
class StopSignals {
public:
  StopSignals() {
    g_stop_signal = 0;
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
  }
  ~StopSignals() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

/// Output falls due on a grid of simulated times k * interval (0: every step). The tolerance
/// absorbs round-off in the accumulated time (half a fixed step; adaptive steps land on the
/// grid, timeTolerance). The grid point at or before the start time counts as written (the
/// initial state, or the checkpoint's on a restart).
class Schedule {
public:
  Schedule(double interval, const CaseDefinition& def, double start)
      : interval_(interval), tolerance_(timeTolerance(def, interval)), last_(index(start)) {}
  bool due(double time) {
    if (interval_ <= 0)
      return true;
    const std::int64_t k = index(time);
    if (k <= last_)
      return false;
    last_ = k;
    return true;
  }

private:
  std::int64_t index(double time) const {
    return interval_ > 0 ? static_cast<std::int64_t>(std::floor((time + tolerance_) / interval_))
                         : 0;
  }
  double interval_, tolerance_;
  std::int64_t last_;
};

/// How the run begins: the initial particles, or a checkpoint's state.
struct Start {
  std::optional<Checkpoint> checkpoint;
  fs::path out_dir;
};

Start chooseStart(const LoadedCase& c, const RunOptions& options) {
  Start s;
  if (options.restart.empty()) {
    s.out_dir =
        options.out_dir.empty() ? fs::path("out") / c.definition.name : fs::path(options.out_dir);
    return s;
  }
  s.checkpoint = checkpointForRestart(options.restart, c, options.force);
  // By default a restart continues the outputs next to its checkpoint.
  s.out_dir =
      options.out_dir.empty() ? fs::path(options.restart).parent_path() : fs::path(options.out_dir);
  if (s.out_dir.empty())
    s.out_dir = ".";
  return s;
}

Simulation makeSimulation(const LoadedCase& c, Start& start) {
  if (!start.checkpoint)
    return Simulation(c.definition, buildParticles(c.definition));
  return Simulation(c.definition, std::move(start.checkpoint->state),
                    start.checkpoint->reference_density);
}

void reportFailure(const NumericalFailure& f, const Simulation& sim, Outputs& out) {
  std::cerr << "isph2: " << f.what() << "\n";
  const ParticleSet& good = sim.state();
  out.writeParticles(good);
  std::cerr << "isph2: the last good state (step " << good.step << ", t = " << good.time
            << " s) is in " << (out.dir / "particles.h5").string() << " and "
            << out.checkpointPath().string() << "\n";
}

/// "5e-04 s", or "adaptive (cfl 0.5, first step <= 6.4e-03 s)" for the start-up line.
std::string dtText(const TimeSettings& t) {
  std::ostringstream m;
  if (t.adaptive)
    m << "adaptive (cfl " << t.cfl << ", first step <= " << t.dt << " s)";
  else
    m << t.dt << " s";
  return m.str();
}

int stopCode(int signal) {
  return signal == SIGTERM ? exitcode::terminated : exitcode::interrupted;
}

/// Steps whose PPE solve was retried with a rebuilt preconditioner (AMG): told at the end
/// of the run, since diagnostics.csv (ppe_retries) is not where a user looks first.
class RetryNotes {
public:
  void note(const StepDiagnostics& d) {
    if (d.ppe_retries == 0)
      return;
    if (steps_.size() < 5)
      steps_.push_back(d.step);
    count_ += d.ppe_retries;
  }
  void print() const {
    if (count_ == 0)
      return;
    std::cerr << "isph2: " << count_ << " PPE solve(s) (step";
    for (std::size_t k = 0; k < steps_.size(); ++k)
      std::cerr << (k ? ", " : " ") << steps_[k];
    std::cerr << (count_ > steps_.size() ? ", ..." : "")
              << ") did not converge with the AMG hierarchy kept from an earlier step and "
                 "were solved again with one rebuilt for their matrix (diagnostics.csv: "
                 "ppe_retries)\n";
  }

private:
  std::vector<std::int64_t> steps_;
  std::size_t count_ = 0;
};

/// The loop of runLoop.
int stepUntilDone(Simulation& sim, Outputs& out, RetryNotes& retries) {
  const CaseDefinition& def = sim.definition();
  const double end = def.time.end_time, start = sim.state().time;
  Schedule particle_schedule(def.output.interval, def, start);
  Schedule diagnostics_schedule(def.output.diagnostics_interval, def, start);
  std::optional<Schedule> checkpoint_schedule;
  if (def.output.checkpoint_interval > 0)
    checkpoint_schedule.emplace(def.output.checkpoint_interval, def, start);
  Progress progress(start, end, isatty(fileno(stderr)) != 0);
  while (sim.state().time < end - timeTolerance(def, end)) {
    if (const int signal = g_stop_signal) {
      progress.finish(sim.state().time, sim.state().step);
      out.writeParticles(sim.state());
      std::cerr << "isph2: " << (signal == SIGTERM ? "terminated" : "interrupted")
                << "; the state at step " << sim.state().step << ", t = " << sim.state().time
                << " s is in " << (out.dir / "particles.h5").string() << " and "
                << out.checkpointPath().string() << "\n";
      return stopCode(signal);
    }
    try {
      sim.step();
    } catch (const NumericalFailure& f) {
      progress.abandon();
      reportFailure(f, sim, out);
      return exitcode::numerical_failure;
    }
    retries.note(sim.diagnostics());
    const ParticleSet& state = sim.state();
    if (diagnostics_schedule.due(state.time)) {
      out.diagnostics.writeRow(diagnosticsRow(sim.diagnostics()));
      out.observables.writeRow(observe(def, state));
    }
    if (particle_schedule.due(state.time))
      out.writeParticles(state);
    if (checkpoint_schedule && checkpoint_schedule->due(state.time))
      out.writeCheckpoint(sim);
    progress.update(state.time, state.step, sim.diagnostics().dt);
  }
  progress.finish(sim.state().time, sim.state().step);
  return exitcode::success;
}

/// Steps until end_time, a numerical failure or a stop signal; returns the exit code.
int runLoop(Simulation& sim, Outputs& out) {
  RetryNotes retries;
  const int code = stepUntilDone(sim, out, retries);
  retries.print();
  return code;
}

} // namespace

int runCommand(const CaseArguments& args, const RunOptions& options) {
  const LoadedCase c = loadCaseFile(args.case_path, args.overrides);
  Start start = chooseStart(c, options);
  const bool restarted = start.checkpoint.has_value();
  Simulation sim = makeSimulation(c, start);
  Outputs out = restarted ? openContinuedOutputs(c, start.out_dir, sim.state())
                          : openFreshOutputs(c, start.out_dir.string());
  std::cerr << "isph2: " << c.definition.name << " (" << c.definition.scheme.preset << "), "
            << sim.state().size() << " particles, dt = " << dtText(c.definition.time) << ", "
            << (restarted
                    ? "from the checkpoint at t = " + std::to_string(sim.state().time) + " s, "
                    : std::string())
            << "to t = " << c.definition.time.end_time << " s -> " << out.dir.string() << "\n";
  if (!restarted) {
    out.writeParticles(sim.state());
    out.observables.writeRow(observe(c.definition, sim.state()));
  }
  // From now on the output directory holds a checkpoint, whenever the run dies (on a
  // restart it may be another directory, or --force may have changed the case).
  out.writeCheckpoint(sim);

  int code = exitcode::success;
  {
    const StopSignals signals;
    code = runLoop(sim, out);
  }
  if (code == exitcode::success)
    out.writeParticles(sim.state()); // the final state, unless it was an output step
  out.writeCheckpoint(sim);          // at exit, also after a failure: the last good state
  out.close();
  return code;
}

} // namespace isph2::app
