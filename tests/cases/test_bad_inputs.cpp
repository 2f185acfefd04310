// Bad case files and bad overrides: each is a CaseError whose message names the file, the
// key and the value, so a user can find and fix it.
#include "cases/case_loader.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

using namespace isph2;

namespace {

const char* const kFile = "bad_case.toml";

/// A small valid case; each table row replaces one line of it (or adds one).
const std::string kValid = R"(
[case]
observables = "dam_break"
[geometry]
tank = { width = 1.0, height = 0.5 }
fluid = [{ origin = [0.0, 0.0], size = [0.2, 0.2] }]
[resolution]
dx = 0.01
[physics]
gravity = [0.0, -9.81]
[time]
dt = 5e-4
end = 0.1
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

struct BadInput {
  const char* what;
  std::string text;
  std::vector<std::string> sets;
  std::vector<std::string> expected; ///< substrings of the message besides the file name
};

std::string messageOf(const BadInput& bad) {
  CaseOverrides o;
  o.sets = bad.sets;
  try {
    (void)loadCaseText(bad.text, kFile, o);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "(no error)";
}

} // namespace

TEST_CASE("the valid base case loads", "[cases][errors]") {
  CHECK_NOTHROW(loadCaseText(kValid, kFile));
}

TEST_CASE("bad inputs name the file, the key and the value", "[cases][errors]") {
  // clang-format off: one row per line reads as a table
  const std::vector<BadInput> table = {
      {"unknown section", kValid + "[outputs]\ninterval = 1\n", {}, {"outputs", "unknown section"}},
      {"unknown key", replaced("dx = 0.01", "dx = 0.01\nspacing = 2"), {}, {"resolution.spacing", "2", "unknown key"}},
      {"unknown key in an inline table", replaced("height = 0.5", "height = 0.5, depth = 3"), {}, {"geometry.tank.depth", "3"}},
      {"wrong type", replaced("dx = 0.01", "dx = \"fine\""), {}, {"resolution.dx", "\"fine\"", "expected a number"}},
      {"wrong type for a vector", replaced("gravity = [0.0, -9.81]", "gravity = -9.81"), {}, {"physics.gravity", "-9.81"}},
      {"section that is not a table", "output = 3\n" + kValid, {}, {"output", "3", "expected a table"}},
      {"dx zero", replaced("dx = 0.01", "dx = 0.0"), {}, {"resolution.dx", "= 0", "must be positive"}},
      {"dx negative", replaced("dx = 0.01", "dx = -0.005"), {}, {"resolution.dx", "-0.005", "must be positive"}},
      {"dx missing", replaced("dx = 0.01", ""), {}, {"resolution.dx", "missing"}},
      {"dt zero", replaced("dt = 5e-4", "dt = 0"), {}, {"time.dt", "0", "must be positive"}},
      {"dt negative", replaced("dt = 5e-4", "dt = -1e-3"), {}, {"time.dt", "-0.001", "must be positive"}},
      {"dt above the gravity limit", replaced("dt = 5e-4", "dt = 0.5"), {}, {"time.dt", "0.5", "gravity limit"}},
      {"end zero", replaced("end = 0.1", "end = 0.0"), {}, {"time.end", "0", "must be positive"}},
      {"h_over_dx too small", replaced("dx = 0.01", "dx = 0.01\nh_over_dx = 0.5"), {}, {"resolution.h_over_dx", "0.5", "[1, 3]"}},
      {"h_over_dx too large", replaced("dx = 0.01", "dx = 0.01\nh_over_dx = 3.5"), {}, {"resolution.h_over_dx", "3.5", "[1, 3]"}},
      {"unknown kernel", replaced("dx = 0.01", "dx = 0.01\nkernel = \"gauss\""), {}, {"resolution.kernel", "\"gauss\""}},
      {"negative density", replaced("gravity = [0.0, -9.81]", "gravity = [0.0, -9.81]\ndensity = -1000"), {}, {"physics.density", "-1000", "must be positive"}},
      {"negative viscosity", replaced("gravity = [0.0, -9.81]", "gravity = [0.0, -9.81]\nviscosity = -1e-6"), {}, {"physics.viscosity", "-1e-06"}},
      {"bad wall name", replaced("gravity = [0.0, -9.81]", "gravity = [0.0, -9.81]\nwall = \"sticky\""), {}, {"physics.wall", "\"sticky\"", "no_slip"}},
      {"column outside its tank", replaced("origin = [0.0, 0.0]", "origin = [0.9, 0.0]"), {}, {"geometry.fluid[0]", "[0.9, 0]", "outside the tank"}},
      {"zero fluid blocks", replaced("fluid = [{ origin = [0.0, 0.0], size = [0.2, 0.2] }]", "fluid = []"), {}, {"geometry.fluid", "[]", "at least one"}},
      {"fluid block of zero size", replaced("size = [0.2, 0.2]", "size = [0.2, 0.0]"), {}, {"geometry.fluid[0].size", "[0.2, 0]", "positive"}},
      {"fluid block without size", replaced(", size = [0.2, 0.2]", ""), {}, {"geometry.fluid[0].size", "missing"}},
      {"bad observables name", replaced("observables = \"dam_break\"", "observables = \"surge\""), {}, {"case.observables", "\"surge\"", "dam_break"}},
      {"bad scheme preset", kValid + "[scheme]\npreset = \"fancy\"\n", {}, {"scheme.preset", "\"fancy\""}},
      {"bad scheme part", kValid + "[scheme]\ndivergence = \"exact\"\n", {}, {"scheme.divergence", "\"exact\""}},
      {"bad solver type", kValid + "[solver]\ntype = \"cg\"\n", {}, {"solver.type", "\"cg\""}},
      {"integer key given a float", kValid + "[solver]\nmax_iterations = 2.5\n", {}, {"solver.max_iterations", "2.5", "integer"}},
      {"periodic box not a multiple of dx", replaced("tank = { width = 1.0, height = 0.5 }", "periodic = { x = true, lo = [0.0, 0.0], hi = [1.005, 1.0] }"), {}, {"geometry.periodic", "1.005", "multiple of resolution.dx"}},
      {"periodic hi below lo", replaced("tank = { width = 1.0, height = 0.5 }", "periodic = { x = true, lo = [1.0, 0.0], hi = [0.0, 1.0] }"), {}, {"geometry.periodic.hi", "[0, 1]"}},
      {"hydrostatic pressure without gravity", replaced("gravity = [0.0, -9.81]", "") + "[initial]\npressure = \"hydrostatic\"\n", {}, {"initial.pressure", "\"hydrostatic\"", "gravity"}},
      {"bad --set key", kValid, {"resolution.spacing=0.02"}, {"--set resolution.spacing=0.02", "resolution.spacing", "unknown key"}},
      {"--set in an unknown section", kValid, {"grid.dx=0.02"}, {"grid.dx", "0.02", "no section"}},
      {"malformed --set (no =)", kValid, {"resolution.dx"}, {"--set resolution.dx", "malformed"}},
      {"malformed --set (no section)", kValid, {"dx=0.02"}, {"--set dx=0.02", "malformed"}},
      {"--set with a bad value", kValid, {"resolution.dx=-0.02"}, {"resolution.dx", "-0.02", "must be positive", "command line"}},
      {"--set with a wrong type", kValid, {"resolution.dx=fine"}, {"resolution.dx", "\"fine\"", "expected a number", "command line"}},
      {"TOML syntax error", replaced("dx = 0.01", "dx = = 0.01"), {}, {":8:6:", "TOML syntax error"}},
      // Non-finite numbers (TOML has nan and inf literals).
      {"dx nan", replaced("dx = 0.01", "dx = nan"), {}, {"resolution.dx", "nan", "must be positive"}},
      {"dx inf", replaced("dx = 0.01", "dx = inf"), {}, {"resolution.dx", "inf", "must be positive"}},
      {"dt nan", replaced("dt = 5e-4", "dt = nan"), {}, {"time.dt", "nan", "must be positive"}},
      {"dt -inf", replaced("dt = 5e-4", "dt = -inf"), {}, {"time.dt", "-inf", "must be positive"}},
      {"end inf", replaced("end = 0.1", "end = inf"), {}, {"time.end", "inf", "must be positive"}},
      {"h_over_dx nan", replaced("dx = 0.01", "dx = 0.01\nh_over_dx = nan"), {}, {"resolution.h_over_dx", "nan", "[1, 3]"}},
      {"tank width nan", replaced("width = 1.0", "width = nan"), {}, {"geometry.tank.width", "nan", "must be positive"}},
      {"fluid origin inf", replaced("origin = [0.0, 0.0]", "origin = [inf, 0.0]"), {}, {"geometry.fluid[0].origin", "inf", "finite"}},
      {"gravity nan", replaced("gravity = [0.0, -9.81]", "gravity = [0.0, nan]"), {}, {"physics.gravity", "nan", "finite"}},
      {"density nan", replaced("gravity = [0.0, -9.81]", "gravity = [0.0, -9.81]\ndensity = nan"), {}, {"physics.density", "nan", "must be positive"}},
      {"scheme alpha nan", kValid + "[scheme]\nalpha = nan\n", {}, {"scheme.alpha", "nan"}},
      {"output interval inf", kValid + "[output]\ninterval = inf\n", {}, {"output.interval", "inf", "must be positive"}},
      {"--set dt nan", kValid, {"time.dt=nan"}, {"time.dt", "nan", "must be positive", "command line"}},
      // Out of range.
      {"density zero", replaced("gravity = [0.0, -9.81]", "gravity = [0.0, -9.81]\ndensity = 0.0"), {}, {"physics.density", "= 0", "must be positive"}},
      {"tank height negative", replaced("height = 0.5", "height = -0.5"), {}, {"geometry.tank.height", "-0.5", "must be positive"}},
      {"column above its tank", replaced("origin = [0.0, 0.0]", "origin = [0.0, 0.4]"), {}, {"geometry.fluid[0]", "[0, 0.4]", "outside the tank"}},
      {"column left of its tank", replaced("origin = [0.0, 0.0]", "origin = [-0.05, 0.0]"), {}, {"geometry.fluid[0]", "[-0.05, 0]", "outside the tank"}},
      {"overlapping fluid blocks", replaced("size = [0.2, 0.2] }]", "size = [0.2, 0.2] }, { origin = [0.1, 0.1], size = [0.2, 0.2] }]"), {}, {"geometry.fluid[1]", "[0.1, 0.1]", "overlaps geometry.fluid[0]", "[0, 0]"}},
      {"fluid block holding no particle", replaced("size = [0.2, 0.2]", "size = [0.2, 0.004]"), {}, {"geometry.fluid[0].size", "[0.2, 0.004]", "holds no particle", "resolution.dx = 0.01"}},
      {"particle count beyond the limit", replaced("dx = 0.01", "dx = 1e-6"), {}, {"resolution.dx", "1e-06", "more than the limit"}},
      {"negative diagnostics interval", kValid + "[output]\ndiagnostics_interval = -1.0\n", {}, {"output.diagnostics_interval", "-1", "zero or positive"}},
      {"solver tolerance out of range", kValid + "[solver]\ntolerance = 2.0\n", {}, {"solver.tolerance", "2", "(0, 1)"}},
      {"disorder of half a spacing", kValid + "[initial]\ndisorder = 0.5\n", {}, {"initial.disorder", "0.5", "[0, 0.5)"}},
      {"negative disorder", kValid + "[initial]\ndisorder = -0.1\n", {}, {"initial.disorder", "-0.1", "[0, 0.5)"}},
      {"disorder nan", kValid + "[initial]\ndisorder = nan\n", {}, {"initial.disorder", "nan", "[0, 0.5)"}},
      {"negative seed", kValid + "[initial]\nseed = -3\n", {}, {"initial.seed", "-3", "zero or positive"}},
      {"checkpoint interval negative", kValid + "[output]\ncheckpoint_interval = -1.0\n", {}, {"output.checkpoint_interval", "-1", "zero or positive"}},
      {"surface jump factor of 1", kValid + "[scheme]\nsurface_jump_factor = 1.0\n", {}, {"scheme.surface_jump_factor", "1", "above 1"}},
      // Wrong types.
      {"fluid not an array", replaced("fluid = [{ origin = [0.0, 0.0], size = [0.2, 0.2] }]", "fluid = 3"), {}, {"geometry.fluid", "3", "expected an array"}},
      {"fluid element not a table", replaced("fluid = [{ origin = [0.0, 0.0], size = [0.2, 0.2] }]", "fluid = [1.0]"), {}, {"geometry.fluid[0]", "1.0", "expected a table"}},
      {"origin of three numbers", replaced("origin = [0.0, 0.0]", "origin = [0.0, 0.0, 0.0]"), {}, {"geometry.fluid[0].origin", "[0.0, 0.0, 0.0]", "two numbers"}},
      {"boolean given a number", kValid + "[scheme.shifting]\nenabled = 1\n", {}, {"scheme.shifting.enabled", "1", "true or false"}},
      {"string given a number", replaced("observables = \"dam_break\"", "observables = 2"), {}, {"case.observables", "2", "expected a string"}},
      {"integer beyond int", kValid + "[solver]\nmax_iterations = 99999999999\n", {}, {"solver.max_iterations", "99999999999", "integer"}},
      {"date as a number", replaced("dt = 5e-4", "dt = 1979-05-27"), {}, {"time.dt", "1979-05-27", "expected a number"}},
      // Truncated text, empty text.
      {"truncated inside a value", kValid.substr(0, kValid.find("size = [0.2,") + 10), {}, {"TOML syntax error"}},
      {"truncated before [resolution]", kValid.substr(0, kValid.find("[resolution]")), {}, {"resolution", "missing"}},
      {"empty text", "", {}, {"resolution", "missing"}},
      // Not UTF-8 (Latin-1 e-acute, a lone continuation byte, a UTF-16 byte-order mark).
      {"Latin-1 byte in a string", replaced("observables = \"dam_break\"", "name = \"caf\xe9\"\nobservables = \"dam_break\""), {}, {":3:12:", "not UTF-8", "0xe9", "key 'name'"}},
      {"lone continuation byte in a comment", "# \x80\n" + kValid, {}, {":1:3:", "not UTF-8", "0x80"}},
      {"UTF-16 text", "\xff\xfe" + kValid, {}, {":1:1:", "not UTF-8", "0xff"}},
      {"overlong UTF-8 form", "# \xc0\xaf\n" + kValid, {}, {":1:3:", "not UTF-8", "0xc0"}},
  };
  // clang-format on
  for (const auto& bad : table) {
    INFO(bad.what);
    const std::string message = messageOf(bad);
    INFO(message);
    CHECK(message.find(kFile) != std::string::npos);
    for (const auto& part : bad.expected)
      CHECK(message.find(part) != std::string::npos);
  }
}

TEST_CASE("a TOML syntax error names file, line and column", "[cases][errors]") {
  const std::string message = messageOf({"syntax", "[resolution]\ndx = 0.01\nkernel = \"wend\n", {}, {}});
  CHECK(message.rfind(std::string(kFile) + ":3:", 0) == 0);
  CHECK(message.find("TOML syntax error") != std::string::npos);
}

TEST_CASE("a missing file is a CaseError naming it", "[cases][errors]") {
  CHECK_THROWS_WITH(loadCase("/nonexistent/case.toml"), Catch::Contains("/nonexistent/case.toml"));
}

namespace {

/// A path in a fresh scratch directory, holding `bytes` unless bytes is nullptr.
std::string scratchFile(const std::string& name, const std::string* bytes) {
  const auto dir = std::filesystem::temp_directory_path() / "isph2_bad_case_files";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::filesystem::remove_all(path);
  if (bytes) {
    std::ofstream out(path, std::ios::binary);
    out << *bytes;
  }
  return path.string();
}

} // namespace

TEST_CASE("bad case files name the file and what is wrong with it", "[cases][errors]") {
  struct BadFile {
    const char* what;
    const char* name;
    std::optional<std::string> bytes; ///< nullopt: no file; "<dir>": a directory
    std::vector<std::string> expected;
  };
  const std::string truncated = kValid.substr(0, kValid.find("[time]") + 10);
  const std::vector<BadFile> table = {
      {"missing file", "missing.toml", std::nullopt, {"cannot open", "No such file"}},
      {"directory", "a_directory.toml", "<dir>", {"is a directory"}},
      {"empty file", "empty.toml", "", {"empty"}},
      {"white space only", "blank.toml", "  \n\t\n", {"empty"}},
      {"truncated file", "truncated.toml", truncated, {":12:", "TOML syntax error"}},
      {"Latin-1 file", "latin1.toml", "# caf\xe9\n" + kValid, {":1:6:", "not UTF-8", "0xe9"}},
  };
  for (const auto& bad : table) {
    INFO(bad.what);
    std::string path;
    if (!bad.bytes) {
      path = scratchFile(bad.name, nullptr);
    } else if (*bad.bytes == "<dir>") {
      path = scratchFile(bad.name, nullptr);
      std::filesystem::create_directories(path);
    } else {
      path = scratchFile(bad.name, &*bad.bytes);
    }
    std::string message = "(no error)";
    try {
      (void)loadCaseFile(path);
    } catch (const CaseError& e) {
      message = e.what();
    }
    INFO(message);
    CHECK(message.rfind(path, 0) == 0); // starts with the file name
    for (const auto& part : bad.expected)
      CHECK(message.find(part) != std::string::npos);
  }
}

TEST_CASE("the base case loads from a file too", "[cases][errors]") {
  CHECK_NOTHROW(loadCaseFile(scratchFile("valid.toml", &kValid)));
}

TEST_CASE("the message format is file: key = value: why", "[cases][errors]") {
  const std::string message = messageOf({"dx", replaced("dx = 0.01", "dx = -0.005"), {}, {}});
  CHECK(message == std::string(kFile) + ": resolution.dx = -0.005: must be positive");
}
