#include "solver/solitary_wave.hpp"

#include "solver/wave_gauges.hpp"

#include <algorithm>
#include <charconv>
#include <limits>

namespace isph2 {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double v) { return shortestNumber(v); }

/// The Goring wave that the case's paddle makes, or nullptr (no wave maker, or a table).
const GoringMotion* theory(const CaseDefinition& def) {
  return def.wave_maker ? def.wave_maker->goring() : nullptr;
}

double start(const CaseDefinition& def) {
  return def.wave_maker ? def.wave_maker->start : 0.0;
}

} // namespace

double stillWaterDepth(const CaseDefinition& def) {
  if (const GoringMotion* g = theory(def))
    return g->depth;
  double top = 0.0;
  for (const FluidBlock& b : def.fluid)
    top = std::max(top, b.origin.y() + b.size.y());
  return top;
}

std::vector<std::string> solitaryWaveColumns(const WaveProbes& probes) {
  std::vector<std::string> c = {"time", "paddle_X", "paddle_U"};
  for (double x : probes.gauges) {
    c.push_back("eta_x" + num(x));
    c.push_back("eta_theory_x" + num(x));
  }
  for (const char* name : {"crest_x", "crest_eta", "crest_x_theory"})
    c.emplace_back(name);
  for (const Vec2& r : probes.velocity) {
    std::string at = "x"; // appended piecewise: "x" + std::string&& trips GCC 12's -Wrestrict
    at += num(r.x());
    at += "_y";
    at += num(r.y());
    c.push_back("u_" + at);
    c.push_back("u_theory_" + at);
  }
  return c;
}

std::vector<double> observeSolitaryWave(const CaseDefinition& def, const ParticleSet& p) {
  const double t = p.time, h = stillWaterDepth(def);
  const GoringMotion* g = theory(def);
  const double t_wave = t - start(def);
  auto etaTheory = [&](double x) { return g ? g->elevation(x, t_wave) : kNaN; };

  std::vector<double> row = {t, def.wave_maker ? def.wave_maker->position(t) : 0.0,
                             def.wave_maker ? def.wave_maker->velocity(t) : 0.0};
  const Kernel kernel = makeKernel(def.scheme.kernel, def.scheme.h_over_dx * def.dx);
  const SurfaceProbe probe(p, kernel, def.dx);
  for (double x : def.probes.gauges) {
    row.push_back(probe.surfaceHeight(x) - h);
    row.push_back(etaTheory(x));
  }
  const double support = kernelSupport(kernel);
  const double width = def.tank ? def.tank->width : 0.0;
  const Crest crest = findCrest(probe, row[1] + support, width - support, def.dx);
  row.push_back(crest.x);
  row.push_back(crest.height - h);
  row.push_back(g ? g->celerity() * t_wave - g->lambda() : kNaN);
  for (const Vec2& r : def.probes.velocity) {
    row.push_back(probe.velocity(r).x());
    const double eta = etaTheory(r.x());
    row.push_back(g ? g->celerity() * eta / (h + eta) : kNaN);
  }
  return row;
}

} // namespace isph2
