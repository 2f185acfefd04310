// The parts of the wave sections that need no TOML: the motion table, and the checks of the
// wave maker and the probes against the rest of the case.
#include "cases/wavemaker_loader.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace isph2 {
namespace {

std::string num(double v) { return shortestNumber(v); }

[[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& why) {
  throw std::invalid_argument(key + " = " + value + ": " + why);
}

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t\r"));
  s.erase(s.find_last_not_of(" \t\r") + 1);
  return s;
}

/// Whether the whole of `text` is a finite number, stored in v.
bool parseNumber(const std::string& text, double& v) {
  const std::string s = trim(text);
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && res.ec == std::errc() && res.ptr == s.data() + s.size() && std::isfinite(v);
}

/// "[x, y]", appended piecewise ("[" + std::string&& trips GCC 12's -Wrestrict).
std::string point(const Vec2& r) {
  std::string out = "[";
  out += num(r.x());
  out += ", ";
  out += num(r.y());
  return out + "]";
}

void validateGoring(const GoringMotion& g, const CaseDefinition& d) {
  if (!d.physics.gravity || !(g.gravity > 0.0))
    fail("wave_maker.motion", "\"goring\"",
         "needs physics.gravity (the wave speed is sqrt(g (h + H)))");
  if (!(g.depth > 0.0) || !std::isfinite(g.depth))
    fail("wave_maker.depth", num(g.depth), "must be positive");
  if (!(g.wave_height > 0.0) || !std::isfinite(g.wave_height))
    fail("wave_maker.wave_height", num(g.wave_height), "must be positive");
  // A solitary wave breaks near H/h = 0.78; Goring's first-order paddle law is meant for
  // waves well below that.
  if (g.wave_height > 0.6 * g.depth)
    fail("wave_maker.wave_height", num(g.wave_height),
         "exceeds 0.6 of the depth " + num(g.depth) + " (solitary waves break near H/h = 0.78)");
  if (!(g.k_lambda > 0.0) || !std::isfinite(g.k_lambda))
    fail("wave_maker.k_lambda", num(g.k_lambda), "must be positive");
  if (g.stroke() > 0.5 * d.tank->width)
    fail("wave_maker.wave_height", num(g.wave_height),
         "gives a stroke of " + num(g.stroke()) + " m, more than half the tank width");
}

void validateProbes(const CaseDefinition& d) {
  for (std::size_t i = 0; i < d.probes.gauges.size(); ++i) {
    const double x = d.probes.gauges[i];
    if (!(x > d.domain_lo.x() && x < d.domain_hi.x()))
      fail("gauges.elevation[" + std::to_string(i) + "]", num(x),
           "lies outside the domain in x [" + num(d.domain_lo.x()) + ", " + num(d.domain_hi.x()) +
               "]");
  }
  for (std::size_t i = 0; i < d.probes.velocity.size(); ++i) {
    const Vec2& r = d.probes.velocity[i];
    if (!((r.array() > d.domain_lo.array()).all() && (r.array() < d.domain_hi.array()).all()))
      fail("gauges.velocity[" + std::to_string(i) + "]", point(r), "lies outside the domain");
  }
  if (d.observables == ObservableSet::SolitaryWave && !d.tank)
    fail("case.observables", "\"solitary_wave\"",
         "needs geometry.tank (the crest is searched between its walls)");
}

} // namespace

TableMotion readMotionTable(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument(path + ": cannot open the motion table");
  TableMotion table;
  table.source = path;
  std::string line;
  std::getline(in, line); // header
  for (int number = 2; std::getline(in, line); ++number) {
    if (trim(line).empty())
      continue;
    const auto comma = line.find(',');
    double t = 0.0, x = 0.0;
    const bool numbers = comma != std::string::npos && parseNumber(line.substr(0, comma), t) &&
                         parseNumber(line.substr(comma + 1), x);
    const std::string where = path + ":" + std::to_string(number) + ": \"" + trim(line) + "\": ";
    if (!numbers)
      throw std::invalid_argument(where + "expected two finite numbers t, X");
    if (!table.time.empty() && !(t > table.time.back()))
      throw std::invalid_argument(where + "t must increase from row to row");
    table.time.push_back(t);
    table.position.push_back(x);
  }
  if (table.time.size() < 2)
    throw std::invalid_argument(path + ": needs at least two rows of t, X after the header");
  return table;
}

std::string resolveBeside(const std::string& case_source, const std::string& name) {
  const std::filesystem::path p(name);
  if (p.is_absolute())
    return name;
  return (std::filesystem::path(case_source).parent_path() / p).string();
}

void validateWaveSections(const CaseDefinition& d) {
  validateProbes(d);
  if (!d.wave_maker)
    return;
  if (!d.tank)
    fail("wave_maker.motion", d.wave_maker->goring() ? "\"goring\"" : "\"table\"",
         "needs geometry.tank (the piston replaces its left wall)");
  if (d.periodic.x)
    fail("wave_maker.motion", d.wave_maker->goring() ? "\"goring\"" : "\"table\"",
         "needs the tank's left wall, which a periodic flume (geometry.periodic.x) has not");
  if (!(d.wave_maker->start >= 0.0) || !std::isfinite(d.wave_maker->start))
    fail("wave_maker.start", num(d.wave_maker->start), "must be zero or positive");
  if (const GoringMotion* g = d.wave_maker->goring())
    validateGoring(*g, d);
}

} // namespace isph2
