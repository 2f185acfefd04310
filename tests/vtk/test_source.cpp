// vtkISPH2Source: the data contract, built-in scenes, overrides and bad case files.
#include "state_support.hpp"

#include <vtkCellArray.h>
#include <vtkInformation.h>
#include <vtkStringArray.h>

using isph2test::ErrorCatcher;
using isph2test::hydrostaticSource;

TEST_CASE("source: the hydrostatic tank follows the data contract", "[vtk][source]") {
  auto s = hydrostaticSource(0.05);
  s->Update();
  vtkPolyData* out = s->GetOutput();
  CHECK(s->GetNumberOfFluidParticles() == 60); // 10 x 6
  REQUIRE(out->GetNumberOfPoints() == s->GetNumberOfParticles());
  CHECK(out->GetNumberOfVerts() == out->GetNumberOfPoints());
  vtkPointData* pd = out->GetPointData();
  for (const char* name : {"velocity", "surface_normal"}) {
    REQUIRE(pd->GetArray(name) != nullptr);
    CHECK(pd->GetArray(name)->GetNumberOfComponents() == 3);
  }
  for (const char* name : {"pressure", "density", "volume", "mass", "kind", "free_surface",
                           "det_L", "lambda_min"}) {
    INFO(name);
    REQUIRE(pd->GetArray(name) != nullptr);
    CHECK(pd->GetArray(name)->GetNumberOfComponents() == 1);
  }
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
    double p[3];
    out->GetPoint(i, p);
    REQUIRE(p[2] == 0.0);
    REQUIRE(pd->GetArray("velocity")->GetComponent(i, 2) == 0.0);
  }
  CHECK(isph2test::fieldValue(out, "time") == 0.0);
  CHECK(isph2test::fieldValue(out, "step") == 0.0);
  CHECK(isph2test::fieldValue(out, "particle_spacing") == 0.05);
  CHECK(isph2test::fieldValue(out, "reference_density") == 1000.0);
  CHECK(out->GetFieldData()->GetArray("gravity")->GetComponent(0, 1) == -9.81);
  auto* toml = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("case_toml"));
  REQUIRE(toml != nullptr);
  CHECK_THAT(toml->GetValue(0), Catch::Contains("dx = 0.05"));
  REQUIRE(s->GetOutputInformation(0)->Has(vtkISPH2Source::CASE_TOML()));
}

TEST_CASE("source: built-in scene names and the defaults", "[vtk][source]") {
  vtkNew<vtkISPH2Source> s;
  CHECK(s->GetCaseFile() == nullptr);
  CHECK(s->GetSchemePreset() == vtkISPH2Source::PRESET_FROM_CASE);
  CHECK(std::string(s->GetSchemePresetAsString()) == "case");
  CHECK(s->GetParticleSpacing() == 0.0);
  s->SetCaseFile("rotating_square");
  s->SetParticleSpacing(0.05);
  s->SetSchemePreset(vtkISPH2Source::PRESET_CONVENTIONAL);
  s->Update();
  CHECK(s->GetNumberOfParticles() == 400);
  CHECK(s->GetOutput()->GetFieldData()->GetArray("gravity") == nullptr); // no gravity
  auto* toml = vtkStringArray::SafeDownCast(
    s->GetOutput()->GetFieldData()->GetAbstractArray("case_toml"));
  CHECK_THAT(toml->GetValue(0), Catch::Contains("conventional"));
}

TEST_CASE("source: --set style settings change the case", "[vtk][source]") {
  auto s = hydrostaticSource(0.05);
  s->AddSetting("geometry.fluid=[{origin = [0.0, 0.0], size = [0.5, 0.2]}]");
  s->Update();
  CHECK(s->GetNumberOfFluidParticles() == 40);
  CHECK(s->GetNumberOfSettings() == 1);
  s->ClearSettings();
  s->Update();
  CHECK(s->GetNumberOfFluidParticles() == 60);
}

TEST_CASE("source: bad case files are errors with the core's message, not crashes",
          "[vtk][source]") {
  auto run = [](vtkISPH2Source* s) {
    auto catcher = vtkSmartPointer<ErrorCatcher>::New();
    s->AddObserver(vtkCommand::ErrorEvent, catcher);
    s->Update();
    CHECK(s->GetOutput()->GetNumberOfPoints() == 0);
    CHECK(s->GetNumberOfParticles() == 0);
    return catcher;
  };
  vtkNew<vtkISPH2Source> none;
  CHECK_THAT(run(none)->last, Catch::Contains("CaseFile is not set"));

  vtkNew<vtkISPH2Source> missing;
  missing->SetCaseFile("/nonexistent/case.toml");
  CHECK_THAT(run(missing)->last,
             Catch::Contains("/nonexistent/case.toml: cannot open the case file"));

  vtkNew<vtkISPH2Source> unknownScene;
  unknownScene->SetCaseFile("no_such_scene");
  CHECK_THAT(run(unknownScene)->last,
             Catch::Contains("no_such_scene: no such case file or built-in scene"));

  auto unknown = hydrostaticSource(0.05);
  unknown->AddSetting("resolution.nope=1");
  CHECK_THAT(run(unknown)->last, Catch::Contains("unknown key resolution.nope"));

  auto bad = hydrostaticSource(0.05);
  bad->AddSetting("time.dt=-1");
  CHECK_THAT(run(bad)->last, Catch::Contains("time.dt"));

  // It recovers once the case is fixed.
  bad->ClearSettings();
  bad->Update();
  CHECK(bad->GetNumberOfFluidParticles() == 60);
}
