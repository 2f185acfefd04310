// Every row of the case-loader's bad-input table (tests/cases/bad_inputs.txt) through
// vtkISPH2Source with the text as its case file: a VTK error (ErrorEvent) whose message
// names the file and contains the row's parts, an empty output, no crash; and the source
// recovers on a good case afterwards.
#include "state_support.hpp"

#include "bad_input_table.hpp"

#include <filesystem>
#include <fstream>

using isph2test::ErrorCatcher;

namespace {

const std::string kTable = ISPH2_TEST_CASES_DIR "/../tests/cases/bad_inputs.txt";

/// Writes the row's case file (or a directory, or nothing) in a fresh scratch directory.
std::string writeRow(const isph2test::BadInputRow& row) {
  const auto dir = std::filesystem::temp_directory_path() / "isph2_vtk_bad_case_files";
  std::filesystem::create_directories(dir);
  const auto path = dir / (row.file_row ? row.name : "bad_case.toml");
  std::filesystem::remove_all(path);
  if (row.directory) {
    std::filesystem::create_directories(path);
  } else if (!row.missing) {
    std::ofstream(path, std::ios::binary) << row.text;
  }
  return path.string();
}

} // namespace

TEST_CASE("source: every row of the case-loader bad-input table is a VTK error",
          "[vtk][source][errors]") {
  const auto table = isph2test::readBadInputTable(kTable);
  REQUIRE(table.size() >= 80);
  // One source for all rows: each bad case must also clear what the previous good one made.
  // ParticleSpacing stays 0 (the case's dx): it would override the rows' dx.
  vtkNew<vtkISPH2Source> source;
  for (const auto& row : table) {
    INFO(kTable << ":" << row.line << ": " << row.what);
    source->SetCaseFile(ISPH2_TEST_CASES_DIR "/hydrostatic.toml");
    source->ClearSettings();
    source->AddSetting("resolution.dx=0.05");
    source->Update();
    REQUIRE(source->GetOutput()->GetNumberOfPoints() > 0);

    const std::string path = writeRow(row);
    source->SetCaseFile(path.c_str());
    source->ClearSettings();
    for (const auto& s : row.sets)
      source->AddSetting(s.c_str());
    auto catcher = vtkSmartPointer<ErrorCatcher>::New();
    const unsigned long tag = source->AddObserver(vtkCommand::ErrorEvent, catcher);
    source->Update();
    source->RemoveObserver(tag);
    INFO(catcher->last);
    CHECK(catcher->count == 1);
    CHECK(catcher->last.find(path) != std::string::npos);
    for (const auto& part : row.expectedFromFile())
      CHECK(catcher->last.find(part) != std::string::npos);
    CHECK(source->GetOutput()->GetNumberOfPoints() == 0);
    CHECK(source->GetNumberOfParticles() == 0);
  }
}
