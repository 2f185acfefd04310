// TOML case files -> CaseDefinition. The document is parsed, the command-line overrides are
// written into it (so they obey the same schema and type checks as the file), then each
// section is read strictly into structs that start from their default member initialisers.
#include "cases/case_loader.hpp"

#include "cases/case_file.hpp"
#include "cases/toml_text.hpp"
#include "cases/wavemaker_loader.hpp"
#include "kernels/kernels.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace isph2 {
namespace {

using toml::node;
using toml::table;
using toml_text::inlineText;
using toml_text::numberText;
using toml_text::writeTable;

/// Accepted keys per table; "geometry.fluid[]" is an element of the fluid array.
const std::map<std::string, std::vector<std::string>>& schema() {
  static const std::map<std::string, std::vector<std::string>> s = {
      {"", {"case", "geometry", "resolution", "physics", "initial", "time", "scheme", "solver",
            "output", "wave_maker", "gauges"}},
      {"case", {"name", "description", "observables"}},
      {"geometry", {"tank", "fluid", "periodic", "domain"}},
      {"geometry.tank", {"width", "height"}},
      {"geometry.fluid[]", {"origin", "size"}},
      {"geometry.periodic", {"x", "y", "lo", "hi"}},
      {"geometry.domain", {"lo", "hi"}},
      {"resolution", {"dx", "h_over_dx", "kernel"}},
      {"physics", {"density", "gravity", "viscosity", "wall"}},
      {"initial", {"velocity", "omega", "speed", "mode", "pressure", "disorder", "seed"}},
      {"time", {"dt", "end", "cfl", "viscous", "gravity", "dt_initial", "dt_max", "dt_growth"}},
      {"scheme", {"preset", "ppe_laplacian", "divergence", "near_surface_det", "alpha", "composite_penalty", "projection",
                  "pressure_gradient", "gradient_kernel", "viscous_laplacian", "xsph",
                  "min_L_condition", "min_M_rcond", "min_stencil_dominance", "eta2_factor",
                  "wall_approach_pressure", "wall_extrapolation", "wall_extrapolation_bound", "wall_guard_gap",
                  "surface_pressure",
                  "clamp_negative_pressure", "surface_jump_factor",
                  "surface_jump_min", "surface", "shifting", "noise_damping",
                  "noise_damping_form"}},
      {"scheme.surface",
       {"method", "lambda_surface", "lambda_interior", "det_surface", "scan_radius_factor"}},
      {"scheme.shifting", {"enabled", "coefficient", "max_fraction", "reference_speed"}},
      {"solver", {"type", "tolerance", "max_iterations", "ilut_drop_tolerance",
                  "ilut_fill_factor", "amg_setup_interval", "amg_strong_threshold",
                  "amg_aggressive_levels", "warm_start", "fail_on_no_convergence"}},
      {"output", {"interval", "diagnostics_interval", "checkpoint_interval"}},
      {"wave_maker", {"motion", "wave_height", "depth", "k_lambda", "table", "start"}},
      {"gauges", {"elevation", "velocity"}},
  };
  return s;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words)
    out += (out.empty() ? "" : ", ") + w;
  return out;
}

/// Strict reading of one document: every accessor checks presence, type and names the
/// dotted key and the value on failure.
class Reader {
public:
  Reader(std::string source, std::set<std::string> from_command_line)
      : source_(std::move(source)), from_command_line_(std::move(from_command_line)) {}

  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& key, const node* value, const std::string& why) const {
    std::string msg = source_ + ": " + key;
    if (value)
      msg += " = " + inlineText(*value);
    msg += ": " + why;
    throw CaseError(msg + note(key));
  }

  /// " (set on the command line)" when key came from --set, --scheme or --until.
  std::string note(const std::string& key) const {
    for (const auto& k : from_command_line_)
      if (key == k || key.rfind(k + ".", 0) == 0 || key.rfind(k + "[", 0) == 0)
        return " (set on the command line)";
    return "";
  }

  /// Unknown keys are errors; schema_path names the table's entry in schema().
  void checkKeys(const table& t, const std::string& schema_path, const std::string& prefix) const {
    const auto& allowed = schema().at(schema_path);
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(dotted(prefix, key), &v,
             std::string(prefix.empty() ? "unknown section" : "unknown key") + " (accepted" +
                 (prefix.empty() ? "" : " in [" + prefix + "]") + ": " + join(allowed) + ")");
    }
  }

  /// A sub-table, checked against the schema; nullptr when absent.
  const table* subtable(const table& parent, const std::string& prefix, std::string_view key,
                        const std::string& schema_path = "") const {
    const node* n = parent.get(key);
    if (!n)
      return nullptr;
    const std::string name = dotted(prefix, std::string(key));
    if (!n->is_table())
      fail(name, n, "expected a table");
    checkKeys(*n->as_table(), schema_path.empty() ? name : schema_path, name);
    return n->as_table();
  }

  double number(const node& n, const std::string& key) const {
    if (const auto* i = n.as_integer())
      return static_cast<double>(i->get());
    if (const auto* f = n.as_floating_point())
      return f->get();
    fail(key, &n, "expected a number");
  }

  Vec2 vec2(const node& n, const std::string& key) const {
    const auto* a = n.as_array();
    if (!a || a->size() != 2 || !a->get(0)->is_number() || !a->get(1)->is_number())
      fail(key, &n, "expected an array of two numbers [x, y]");
    return {number(*a->get(0), key), number(*a->get(1), key)};
  }

  void read(const table& t, const std::string& prefix, std::string_view key, double& out) const {
    if (const node* n = t.get(key))
      out = number(*n, dotted(prefix, std::string(key)));
  }
  void read(const table& t, const std::string& prefix, std::string_view key, int& out) const {
    if (const node* n = t.get(key)) {
      const auto* i = n->as_integer();
      if (!i || i->get() < std::numeric_limits<int>::min() || i->get() > std::numeric_limits<int>::max())
        fail(dotted(prefix, std::string(key)), n, "expected an integer");
      out = static_cast<int>(i->get());
    }
  }
  void read(const table& t, const std::string& prefix, std::string_view key, bool& out) const {
    if (const node* n = t.get(key)) {
      if (!n->is_boolean())
        fail(dotted(prefix, std::string(key)), n, "expected true or false");
      out = n->as_boolean()->get();
    }
  }
  void read(const table& t, const std::string& prefix, std::string_view key, std::string& out) const {
    if (const node* n = t.get(key)) {
      if (!n->is_string())
        fail(dotted(prefix, std::string(key)), n, "expected a string");
      out = n->as_string()->get();
    }
  }
  void read(const table& t, const std::string& prefix, std::string_view key, Vec2& out) const {
    if (const node* n = t.get(key))
      out = vec2(*n, dotted(prefix, std::string(key)));
  }
  /// A name parsed by parse (which throws std::invalid_argument listing accepted names).
  template <class E, class Parse>
  void readEnum(const table& t, const std::string& prefix, std::string_view key, E& out,
                Parse parse) const {
    std::string text;
    read(t, prefix, key, text);
    if (!t.get(key))
      return;
    try {
      out = parse(text);
    } catch (const std::invalid_argument& e) {
      fail(dotted(prefix, std::string(key)), t.get(key), e.what());
    }
  }

  static std::string dotted(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
  }

private:
  std::string source_;
  std::set<std::string> from_command_line_;
};

// ---- overrides ---------------------------------------------------------------------------

/// Writes value at the dotted path, creating tables on the way.
void assign(table& root, const std::vector<std::string>& path, const node& value,
            const Reader& r, const std::string& what) {
  table* t = &root;
  std::string prefix;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    prefix = Reader::dotted(prefix, path[i]);
    if (!t->get(path[i]))
      t->insert(path[i], table{});
    t = t->get(path[i])->as_table();
    if (!t)
      throw CaseError(r.source() + ": " + what + ": " + prefix + " is not a table");
  }
  value.visit([&](auto&& v) { t->insert_or_assign(path.back(), v); });
}

/// The --set value as a TOML value; a bare word (or anything else unparsable) is a string.
toml::table parseSetValue(const std::string& text) {
  try {
    table doc = toml::parse("v = " + text, std::string_view("--set"));
    if (doc.size() == 1 && doc.get("v"))
      return doc;
  } catch (const toml::parse_error&) {
  }
  table doc;
  doc.insert("v", text);
  return doc;
}

/// Applies one "section.key=value"; returns the dotted key.
std::string applySet(table& root, const std::string& set, const Reader& r) {
  const std::string what = "--set " + set;
  const auto eq = set.find('=');
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
  };
  const std::string key = trim(set.substr(0, eq));
  std::vector<std::string> path;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    path.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos)
      break;
    start = dot + 1;
  }
  const bool empty_part = std::any_of(path.begin(), path.end(), [](auto& p) { return p.empty(); });
  if (eq == std::string::npos || key.empty() || empty_part || path.size() < 2)
    throw CaseError(r.source() + ": " + what + ": malformed, expected section.key=value");
  std::string table_path;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    table_path = Reader::dotted(table_path, path[i]);
  const auto it = schema().find(table_path);
  const bool known = it != schema().end() &&
                     std::find(it->second.begin(), it->second.end(), path.back()) != it->second.end();
  if (!known)
    throw CaseError(r.source() + ": " + what + ": unknown key " + key +
                    (it != schema().end() ? " (accepted in [" + table_path + "]: " + join(it->second) + ")"
                                          : " (no section [" + table_path + "])"));
  const table value = parseSetValue(trim(set.substr(eq + 1)));
  assign(root, path, *value.get("v"), r, what);
  return key;
}

/// Keys written by the overrides, for the "(set on the command line)" note.
std::set<std::string> overriddenKeys(const CaseOverrides& o) {
  std::set<std::string> keys;
  if (o.scheme_preset)
    keys.insert("scheme.preset");
  if (o.until)
    keys.insert("time.end");
  for (const auto& s : o.sets)
    keys.insert(s.substr(0, s.find('=')));
  return keys;
}

void applyOverrides(table& root, const CaseOverrides& o, const Reader& r) {
  if (o.scheme_preset)
    assign(root, {"scheme", "preset"}, toml::value<std::string>(*o.scheme_preset), r, "--scheme");
  if (o.until)
    assign(root, {"time", "end"}, toml::value<double>(*o.until), r, "--until");
  for (const auto& s : o.sets)
    applySet(root, s, r);
}

// ---- sections ------------------------------------------------------------------------------

void readCaseSection(const Reader& r, const table& root, CaseDefinition& d) {
  const table* t = r.subtable(root, "", "case");
  if (!t)
    return;
  r.read(*t, "case", "name", d.name);
  std::string description; // documentation only: checked, not stored
  r.read(*t, "case", "description", description);
  r.readEnum(*t, "case", "observables", d.observables, parseObservableSet);
}

void readFluidBlocks(const Reader& r, const node& n, CaseDefinition& d) {
  const auto* a = n.as_array();
  if (!a)
    r.fail("geometry.fluid", &n, "expected an array of tables [{origin = [x, y], size = [w, h]}]");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string key = "geometry.fluid[" + std::to_string(i) + "]";
    const auto* t = a->get(i)->as_table();
    if (!t)
      r.fail(key, a->get(i), "expected a table {origin = [x, y], size = [w, h]}");
    r.checkKeys(*t, "geometry.fluid[]", key);
    FluidBlock block;
    for (const char* part : {"origin", "size"})
      if (!t->get(part))
        r.fail(key + "." + part, nullptr, "missing (each fluid block needs origin and size)");
    r.read(*t, key, "origin", block.origin);
    r.read(*t, key, "size", block.size);
    d.fluid.push_back(block);
  }
}

/// Returns true when the file gives the domain explicitly.
bool readGeometry(const Reader& r, const table& root, CaseDefinition& d) {
  const table* g = r.subtable(root, "", "geometry");
  if (!g)
    return false;
  if (const table* t = r.subtable(*g, "geometry", "tank")) {
    Tank tank;
    r.read(*t, "geometry.tank", "width", tank.width);
    r.read(*t, "geometry.tank", "height", tank.height);
    d.tank = tank;
  }
  if (const node* n = g->get("fluid"))
    readFluidBlocks(r, *n, d);
  if (const table* t = r.subtable(*g, "geometry", "periodic")) {
    r.read(*t, "geometry.periodic", "x", d.periodic.x);
    r.read(*t, "geometry.periodic", "y", d.periodic.y);
    r.read(*t, "geometry.periodic", "lo", d.periodic.lo);
    r.read(*t, "geometry.periodic", "hi", d.periodic.hi);
  }
  const table* t = r.subtable(*g, "geometry", "domain");
  if (t) {
    r.read(*t, "geometry.domain", "lo", d.domain_lo);
    r.read(*t, "geometry.domain", "hi", d.domain_hi);
  }
  return t != nullptr;
}

/// [resolution] and [scheme]: the preset first, then every explicit key on top of it.
void readScheme(const Reader& r, const table& root, CaseDefinition& d) {
  const table* s = r.subtable(root, "", "scheme");
  std::string preset = SchemeSettings{}.preset;
  if (s)
    r.read(*s, "scheme", "preset", preset);
  try {
    d.scheme = SchemeSettings::preset_named(preset);
  } catch (const std::invalid_argument& e) {
    r.fail("scheme.preset", s ? s->get("preset") : nullptr, e.what());
  }
  if (const table* t = r.subtable(root, "", "resolution")) {
    if (!t->get("dx"))
      r.fail("resolution.dx", nullptr, "missing (the particle spacing is required)");
    r.read(*t, "resolution", "dx", d.dx);
    r.read(*t, "resolution", "h_over_dx", d.scheme.h_over_dx);
    r.read(*t, "resolution", "kernel", d.scheme.kernel);
  } else {
    r.fail("resolution", nullptr, "missing section (resolution.dx is required)");
  }
  if (!s)
    return;
  SchemeSettings& c = d.scheme;
  r.readEnum(*s, "scheme", "ppe_laplacian", c.ppe.laplacian, parsePpeLaplacian);
  r.readEnum(*s, "scheme", "divergence", c.ppe.divergence, parseDivergenceForm);
  r.read(*s, "scheme", "near_surface_det", c.ppe.near_surface_det);
  r.read(*s, "scheme", "alpha", c.ppe.alpha);
  r.read(*s, "scheme", "composite_penalty", c.ppe.composite_penalty);
  r.readEnum(*s, "scheme", "projection", c.ppe.projection, parseProjectionForm);
  r.read(*s, "scheme", "wall_approach_pressure", c.ppe.wall_approach_pressure);
  r.readEnum(*s, "scheme", "wall_extrapolation", c.ppe.wall_extrapolation, parseWallExtrapolation);
  r.readEnum(*s, "scheme", "surface_pressure", c.ppe.surface_pressure, parseSurfacePressure);
  r.read(*s, "scheme", "wall_extrapolation_bound", c.ppe.wall_extrapolation_bound);
  r.read(*s, "scheme", "wall_guard_gap", c.ppe.wall_guard_gap);
  r.read(*s, "scheme", "clamp_negative_pressure", c.ppe.clamp_negative_pressure);
  r.readEnum(*s, "scheme", "pressure_gradient", c.pressure_gradient, parsePressureGradientForm);
  r.readEnum(*s, "scheme", "gradient_kernel", c.gradient_kernel, parseGradientKernel);
  r.readEnum(*s, "scheme", "viscous_laplacian", c.viscous_laplacian, parseViscousLaplacian);
  r.read(*s, "scheme", "xsph", c.xsph.epsilon);
  r.read(*s, "scheme", "noise_damping", c.noise_damping);
  r.readEnum(*s, "scheme", "noise_damping_form", c.noise_damping_form, parseNoiseDampingForm);
  r.read(*s, "scheme", "min_L_condition", c.geometry.min_L_condition);
  r.read(*s, "scheme", "min_M_rcond", c.sph2.min_M_rcond);
  r.read(*s, "scheme", "min_stencil_dominance", c.sph2.min_stencil_dominance);
  r.read(*s, "scheme", "eta2_factor", c.sph2.eta2_factor);
  r.read(*s, "scheme", "surface_jump_factor", c.checks.surface_jump_factor);
  r.read(*s, "scheme", "surface_jump_min", c.checks.surface_jump_min);
  if (const table* t = r.subtable(*s, "scheme", "surface")) {
    r.readEnum(*t, "scheme.surface", "method", c.surface.method, parseSurfaceMethod);
    r.read(*t, "scheme.surface", "lambda_surface", c.surface.lambda_surface);
    r.read(*t, "scheme.surface", "lambda_interior", c.surface.lambda_interior);
    r.read(*t, "scheme.surface", "det_surface", c.surface.det_surface);
    r.read(*t, "scheme.surface", "scan_radius_factor", c.surface.scan_radius_factor);
  }
  if (const table* t = r.subtable(*s, "scheme", "shifting")) {
    r.read(*t, "scheme.shifting", "enabled", c.shifting.enabled);
    r.read(*t, "scheme.shifting", "coefficient", c.shifting.coefficient);
    r.read(*t, "scheme.shifting", "max_fraction", c.shifting.max_fraction);
    r.read(*t, "scheme.shifting", "reference_speed", c.shifting.reference_speed);
  }
}

void readSolver(const Reader& r, const table& root, LinearSolverSettings& s) {
  const table* t = r.subtable(root, "", "solver");
  if (!t)
    return;
  r.readEnum(*t, "solver", "type", s.kind, parseLinearSolverKind);
  r.read(*t, "solver", "tolerance", s.tolerance);
  r.read(*t, "solver", "max_iterations", s.max_iterations);
  r.read(*t, "solver", "ilut_drop_tolerance", s.ilut_drop_tolerance);
  r.read(*t, "solver", "ilut_fill_factor", s.ilut_fill_factor);
  r.read(*t, "solver", "amg_setup_interval", s.amg_setup_interval);
  r.read(*t, "solver", "amg_strong_threshold", s.amg_strong_threshold);
  r.read(*t, "solver", "amg_aggressive_levels", s.amg_aggressive_levels);
  r.read(*t, "solver", "warm_start", s.warm_start);
  r.read(*t, "solver", "fail_on_no_convergence", s.fail_on_no_convergence);
}

void readPhysicsAndInitial(const Reader& r, const table& root, CaseDefinition& d) {
  if (const table* t = r.subtable(root, "", "physics")) {
    r.read(*t, "physics", "density", d.physics.density);
    if (const node* g = t->get("gravity"))
      d.physics.gravity = r.vec2(*g, "physics.gravity");
    r.read(*t, "physics", "viscosity", d.physics.kinematic_viscosity);
    r.readEnum(*t, "physics", "wall", d.physics.no_slip, [](std::string_view w) {
      if (w == "no_slip" || w == "free_slip")
        return w == "no_slip";
      throw std::invalid_argument("unknown wall condition (accepted: no_slip, free_slip)");
    });
  }
  if (const table* t = r.subtable(root, "", "initial")) {
    r.readEnum(*t, "initial", "velocity", d.initial.velocity, parseInitialVelocity);
    r.read(*t, "initial", "omega", d.initial.omega);
    r.read(*t, "initial", "speed", d.initial.speed);
    r.read(*t, "initial", "mode", d.initial.mode);
    r.readEnum(*t, "initial", "pressure", d.initial.pressure, parseInitialPressure);
    r.read(*t, "initial", "disorder", d.initial.disorder);
    r.read(*t, "initial", "seed", d.initial.seed);
  }
}

/// time.dt: a number of seconds (fixed) or "adaptive", with the keys only an adaptive dt
/// takes. Without time.dt_initial the first step's bound comes from the limits (after the
/// physics and the resolution are read).
void readTimeStep(const Reader& r, const table& t, CaseDefinition& d) {
  const node* dt = t.get("dt");
  d.time.adaptive = dt && dt->is_string();
  if (d.time.adaptive && dt->as_string()->get() != "adaptive")
    r.fail("time.dt", dt, "expected a number of seconds or \"adaptive\"");
  if (!d.time.adaptive) {
    r.read(t, "time", "dt", d.time.dt);
    for (const char* key : {"dt_initial", "dt_max", "dt_growth"})
      if (const node* n = t.get(key))
        r.fail(std::string("time.") + key, n, "only with time.dt = \"adaptive\"");
    return;
  }
  r.read(t, "time", "dt_initial", d.time.dt); // without it: setAdaptiveStart
  r.read(t, "time", "dt_max", d.time.dt_max);
  r.read(t, "time", "dt_growth", d.time.dt_growth);
}

/// An adaptive case without time.dt_initial starts from the limits known before the run.
void setAdaptiveStart(const Reader& r, const table& root, CaseDefinition& d) {
  if (!d.time.adaptive || root.at_path("time.dt_initial"))
    return; // a given dt_initial is validate()'s to check, also a nan
  d.time.dt = adaptiveStartDt(d);
  if (!std::isfinite(d.time.dt))
    r.fail("time.dt", root.at_path("time.dt").node(),
           "needs time.dt_initial or time.dt_max here: without gravity or viscosity no limit "
           "bounds the first step");
}

void readTimeAndOutput(const Reader& r, const table& root, CaseDefinition& d) {
  if (const table* t = r.subtable(root, "", "time")) {
    readTimeStep(r, *t, d);
    r.read(*t, "time", "end", d.time.end_time);
    r.read(*t, "time", "cfl", d.time.cfl);
    r.read(*t, "time", "viscous", d.time.viscous);
    r.read(*t, "time", "gravity", d.time.gravity);
  }
  if (const table* t = r.subtable(root, "", "output")) {
    r.read(*t, "output", "interval", d.output.interval);
    r.read(*t, "output", "diagnostics_interval", d.output.diagnostics_interval);
    r.read(*t, "output", "checkpoint_interval", d.output.checkpoint_interval);
  }
}

std::string effectiveText(const table& root, const std::string& source, const CaseOverrides& o) {
  auto oneLine = [](std::string s) { // a --set value may hold a line break
    std::replace_if(s.begin(), s.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    return s;
  };
  std::ostringstream os;
  os << "# The case as it was run: " << oneLine(source) << " with the command-line overrides applied.\n";
  if (o.scheme_preset)
    os << "#   --scheme " << *o.scheme_preset << "\n";
  for (const auto& s : o.sets)
    os << "#   --set " << oneLine(s) << "\n";
  if (o.until)
    os << "#   --until " << numberText(*o.until) << "\n";
  writeTable(os, root, "");
  return os.str();
}

} // namespace

LoadedCase loadCaseText(std::string_view toml_text, const std::string& source_name,
                        const CaseOverrides& overrides) {
  checkUtf8(toml_text, source_name);
  table root;
  try {
    root = toml::parse(toml_text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    throw CaseError(source_name + ":" + std::to_string(e.source().begin.line) + ":" +
                    std::to_string(e.source().begin.column) + ": TOML syntax error: " +
                    std::string(e.description()));
  }
  const Reader r(source_name, overriddenKeys(overrides));
  applyOverrides(root, overrides, r);
  r.checkKeys(root, "", "");

  LoadedCase out;
  CaseDefinition& d = out.definition;
  d.source_file = source_name;
  d.name = std::filesystem::path(source_name).stem().string();
  readCaseSection(r, root, d);
  const bool explicit_domain = readGeometry(r, root, d);
  readScheme(r, root, d);
  readSolver(r, root, d.scheme.solver);
  readPhysicsAndInitial(r, root, d);
  readTimeAndOutput(r, root, d);
  readWaveSections(r, root, d);
  if (!explicit_domain)
    setDefaultDomain(d);
  setAdaptiveStart(r, root, d);
  try {
    d.validate();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    throw CaseError(source_name + ": " + msg + r.note(msg.substr(0, msg.find(' '))));
  }
  // The copy keeps the case's name even when saved under another file name (case.toml).
  if (!root.contains("case"))
    root.insert("case", table{});
  if (table* c = root.get("case")->as_table(); c && !c->contains("name"))
    c->insert("name", d.name);
  out.effective_toml = effectiveText(root, source_name, overrides);
  return out;
}

CaseDefinition loadCase(const std::string& path, const CaseOverrides& overrides) {
  return loadCaseFile(path, overrides).definition;
}

std::string effectiveCaseToml(const std::string& path, const CaseOverrides& overrides) {
  return loadCaseFile(path, overrides).effective_toml;
}

} // namespace isph2
