#include "solver/time_step.hpp"

#include <algorithm>
#include <cmath>

namespace isph2 {
namespace {

double fastestFluid(const ParticleSet& p) {
  double v2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid)
      v2 = std::max(v2, p.velocity[i].squaredNorm());
  return std::sqrt(v2);
}

/// The next point of the grid k * interval after `time` (infinite for interval 0: none).
double nextGridPoint(double interval, double time) {
  if (!(interval > 0.0))
    return INFINITY;
  const double k = std::floor((time + kLandingTolerance * interval) / interval) + 1.0;
  return k * interval;
}

} // namespace

double adaptiveDt(const CaseDefinition& def, double max_speed, double previous, bool first) {
  const double bound = first ? def.time.dt : def.time.dt_growth * previous;
  return std::min({dtLimits(def, max_speed).smallest(), def.time.dt_max, bound});
}

double nextLanding(const CaseDefinition& def, double time) {
  const double end = def.time.end_time;
  // Past the end (a tool stepping on), only the output grids are left to land on.
  const bool end_ahead = end > time + kLandingTolerance * end;
  return std::min({nextGridPoint(def.output.interval, time),
                   nextGridPoint(def.output.diagnostics_interval, time),
                   end_ahead ? end : INFINITY});
}

StepPlan planStep(const CaseDefinition& def, const ParticleSet& state) {
  StepPlan plan;
  if (!def.time.adaptive) {
    plan.dt = plan.natural = def.time.dt;
    plan.end_time = state.time + def.time.dt;
    return plan;
  }
  // A state without a previous step (step 0, or a dt nobody set) starts from time.dt.
  const bool first = state.step == 0 || !(state.dt > 0.0);
  plan.natural = adaptiveDt(def, fastestFluid(state), state.dt, first);
  plan.dt = plan.natural;
  plan.end_time = state.time + plan.dt;
  const double landing = nextLanding(def, state.time);
  const double remaining = landing - state.time; // infinite: nothing to land on
  if (remaining <= plan.dt) {
    plan.dt = remaining;
    plan.end_time = landing; // exactly, not state.time + remaining
  } else if (remaining < 2.0 * plan.dt) {
    plan.dt = 0.5 * remaining;
    plan.end_time = state.time + plan.dt;
  }
  return plan;
}

double timeTolerance(const CaseDefinition& def, double scale) {
  return def.time.adaptive ? kLandingTolerance * scale : 0.5 * def.time.dt;
}

} // namespace isph2
