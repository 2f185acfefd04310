// Bad case files and bad overrides: each is a CaseError whose message names the file, the
// key and the value, so a user can find and fix it.
#include "cases/case_loader.hpp"

#include "bad_input_table.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace isph2;

namespace {

const char* const kFile = "bad_case.toml";

/// The table shared with the VTK and Python tests (bad_inputs.txt describes its format).
const std::string kTable = ISPH2_CASES_DIR "/../tests/cases/bad_inputs.txt";

/// A small valid case that the table's rows edit (read on first use, not at start-up, so
/// that a missing file fails a test rather than the test discovery).
const std::string& validCase() {
  static const std::string text = isph2test::badInputBase(kTable);
  return text;
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = validCase();
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

struct BadInput {
  std::string what;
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
  CHECK_NOTHROW(loadCaseText(validCase(), kFile));
}

TEST_CASE("bad inputs name the file, the key and the value", "[cases][errors]") {
  const auto table = isph2test::readBadInputTable(kTable);
  REQUIRE(table.size() >= 80);
  for (const auto& row : table) {
    if (row.file_row)
      continue; // the file test below
    INFO(kTable << ":" << row.line << ": " << row.what);
    const std::string message = messageOf({row.what, row.text, row.sets, {}});
    INFO(message);
    CHECK(message.find(kFile) != std::string::npos);
    for (const auto& part : row.expected)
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
  // The file rows of the table, and its text rows written to a file.
  const auto table = isph2test::readBadInputTable(kTable);
  int files = 0;
  for (const auto& row : table) {
    INFO(kTable << ":" << row.line << ": " << row.what);
    std::string path = scratchFile(row.file_row ? row.name : "row.toml", nullptr);
    if (row.directory) {
      std::filesystem::create_directories(path);
    } else if (!row.missing) {
      path = scratchFile(row.file_row ? row.name : "row.toml", &row.text);
    }
    files += row.file_row;
    CaseOverrides o;
    o.sets = row.sets;
    std::string message = "(no error)";
    try {
      (void)loadCaseFile(path, o);
    } catch (const CaseError& e) {
      message = e.what();
    }
    INFO(message);
    CHECK(message.rfind(path, 0) == 0); // starts with the file name
    for (const auto& part : row.expectedFromFile())
      CHECK(message.find(part) != std::string::npos);
  }
  CHECK(files >= 6);
}

TEST_CASE("the base case loads from a file too", "[cases][errors]") {
  CHECK_NOTHROW(loadCaseFile(scratchFile("valid.toml", &validCase())));
}

TEST_CASE("the message format is file: key = value: why", "[cases][errors]") {
  const std::string message = messageOf({"dx", replaced("dx = 0.01", "dx = -0.005"), {}, {}});
  CHECK(message == std::string(kFile) + ": resolution.dx = -0.005: must be positive");
}
