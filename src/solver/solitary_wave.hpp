// The observables of a wave-maker case (observables = "solitary_wave"): the paddle motion,
// the free-surface gauges, the crest and the velocity probes, each next to the Goring
// solitary wave it should be (wave_gauges.hpp says how the surface is read from particles).
//
// Theory (the case's Goring motion; NaN for a table motion): with t' = t - start,
//   eta(x, t) = H sech^2(k (x - c t' + lambda)), crest at x = c t' - lambda,
//   u = c eta / (h + eta) (depth-uniform to first order, the paddle's own law).
// Elevations are measured from the still-water level h.
#pragma once

#include "cases/case_definition.hpp"
#include "particles/particle_set.hpp"

#include <string>
#include <vector>

namespace isph2 {

std::vector<std::string> solitaryWaveColumns(const WaveProbes& probes);

/// One row: time, paddle_X, paddle_U, gauges, crest, probes (solitaryWaveColumns order).
/// The crest is searched from a kernel support beyond the paddle's face to a support before
/// the far wall, every dx.
std::vector<double> observeSolitaryWave(const CaseDefinition& def, const ParticleSet& p);

/// Still-water depth h: the Goring motion's depth, else the top of the fluid blocks.
double stillWaterDepth(const CaseDefinition& def);

} // namespace isph2
