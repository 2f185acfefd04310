// The wave sections of a case file, internal to the case loader (case_loader.cpp calls
// readWaveSections with its strict Reader; the schema lines are in its schema()):
//   [wave_maker]  motion = goring|table (required), wave_height (H, goring), depth (h, goring;
//                 default: the top of the fluid blocks), k_lambda (goring, default 3.8),
//                 table (table: CSV file of t, X with a header line, relative to the case
//                 file), start (simulated time the motion starts, default 0)
//   [gauges]      elevation = [x, ...] (free-surface gauges), velocity = [[x, y], ...]
//                 (horizontal-velocity probes)
// A case without [wave_maker] has no piston: the tank keeps its left wall.
#pragma once

#include "cases/case_definition.hpp"

#include <toml++/toml.h>

#include <string>

namespace isph2 {

/// Reads a (t, X) table: a header line, then two numbers per line separated by a comma.
/// Throws std::invalid_argument naming the file, the line and the value.
TableMotion readMotionTable(const std::string& path);

/// The file `name` given in a case read from `case_source`: relative names are taken from
/// the case file's folder.
std::string resolveBeside(const std::string& case_source, const std::string& name);

/// Checks the wave maker and the probes against the rest of the case; throws
/// std::invalid_argument "key = value: why" (called by CaseDefinition::validate).
void validateWaveSections(const CaseDefinition& d);

/// [wave_maker]: the motion and its parameters (see readWaveSections).
template <class Reader>
void readWaveMaker(const Reader& r, const toml::table& root, CaseDefinition& d) {
  if (const toml::table* t = r.subtable(root, "", "wave_maker")) {
    std::string motion;
    if (!t->get("motion"))
      r.fail("wave_maker.motion", nullptr, "missing (accepted: goring, table)");
    r.read(*t, "wave_maker", "motion", motion);
    WaveMaker wm;
    r.read(*t, "wave_maker", "start", wm.start);
    if (motion == "goring") {
      GoringMotion g;
      if (!t->get("wave_height"))
        r.fail("wave_maker.wave_height", nullptr, "missing (the Goring motion needs H)");
      r.read(*t, "wave_maker", "wave_height", g.wave_height);
      for (const FluidBlock& b : d.fluid) // still water: the top of the fluid
        g.depth = std::max(g.depth, b.origin.y() + b.size.y());
      r.read(*t, "wave_maker", "depth", g.depth);
      r.read(*t, "wave_maker", "k_lambda", g.k_lambda);
      g.gravity = d.physics.gravity ? d.physics.gravity->norm() : 0.0;
      wm.motion = g;
    } else if (motion == "table") {
      std::string file;
      if (!t->get("table"))
        r.fail("wave_maker.table", nullptr, "missing (the table motion needs a CSV file of t, X)");
      r.read(*t, "wave_maker", "table", file);
      try {
        wm.motion = readMotionTable(resolveBeside(r.source(), file));
      } catch (const std::invalid_argument& e) {
        r.fail("wave_maker.table", t->get("table"), e.what());
      }
    } else {
      r.fail("wave_maker.motion", t->get("motion"), "unknown motion (accepted: goring, table)");
    }
    d.wave_maker = wm;
  }
}

/// [gauges]: the x of the free-surface gauges and the points of the velocity probes.
template <class Reader>
void readGauges(const Reader& r, const toml::table& root, CaseDefinition& d) {
  if (const toml::table* t = r.subtable(root, "", "gauges")) {
    if (const toml::node* n = t->get("elevation")) {
      const auto* a = n->as_array();
      if (!a)
        r.fail("gauges.elevation", n, "expected an array of x positions [x1, x2, ...]");
      for (std::size_t i = 0; i < a->size(); ++i)
        d.probes.gauges.push_back(
            r.number(*a->get(i), "gauges.elevation[" + std::to_string(i) + "]"));
    }
    if (const toml::node* n = t->get("velocity")) {
      const auto* a = n->as_array();
      if (!a)
        r.fail("gauges.velocity", n, "expected an array of points [[x, y], ...]");
      for (std::size_t i = 0; i < a->size(); ++i)
        d.probes.velocity.push_back(
            r.vec2(*a->get(i), "gauges.velocity[" + std::to_string(i) + "]"));
    }
  }
}

/// Reads [wave_maker] and [gauges] with the loader's Reader (its subtable, read, vec2,
/// number and fail; see case_loader.cpp). Call after [geometry] and [physics] are read: the
/// default depth and the gravity come from them.
template <class Reader>
void readWaveSections(const Reader& r, const toml::table& root, CaseDefinition& d) {
  readWaveMaker(r, root, d);
  readGauges(r, root, d);
}

} // namespace isph2
