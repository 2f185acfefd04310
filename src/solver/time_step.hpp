// The time step of each step: the case's fixed dt, or an adaptive one chosen from the
// time-step limits (cases/case_definition.hpp dtLimits), bounded in its growth and shortened
// so that steps land exactly on the output times and the end time.
#pragma once

#include "cases/case_definition.hpp"
#include "particles/particle_set.hpp"

namespace isph2 {

/// One step's size. `dt` is what the step integrates over and ends at `end_time` (exactly an
/// output or end time when the step lands there); `natural` is the dt the limits and the
/// growth bound allowed before that shortening: the next step grows from it (it is the
/// state's dt), so an output time costs one short step, not a dip the growth bound climbs
/// out of for several.
struct StepPlan {
  double dt = 0.0;
  double natural = 0.0;
  double end_time = 0.0;
};

/// Relative tolerance (of an output interval or the end time) within which a time counts as
/// on that grid point: adaptive steps land on them to round-off, and none ends nearer
/// without landing (a step stops short of a landing by at least about dt / 2).
inline constexpr double kLandingTolerance = 1e-9;

/// The dt the limits allow at a fluid speed `max_speed`, within dt_max and the growth bound:
/// dt_growth * previous, or the first step's bound time.dt when `first`.
double adaptiveDt(const CaseDefinition& def, double max_speed, double previous, bool first);

/// The first time after `time` that a step must land on: the next multiple of the particle
/// and diagnostics intervals (those > 0) or the end time, whichever comes first.
double nextLanding(const CaseDefinition& def, double time);

/// The step from `state`: the fixed dt (end time state.time + dt, as ever), or the adaptive
/// dt from the state's fastest fluid particle and its dt, shortened to land on nextLanding.
/// A landing within 2 dt is reached in two equal steps, so no sliver of a step is left.
StepPlan planStep(const CaseDefinition& def, const ParticleSet& state);

/// Half a step for a fixed dt (round-off in the accumulated time); for an adaptive one the
/// landing tolerance of `scale` (an interval or the end time), as its steps land exactly.
double timeTolerance(const CaseDefinition& def, double scale);

} // namespace isph2
