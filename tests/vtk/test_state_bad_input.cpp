// Bad inputs to vtkISPH2Step and vtkISPH2PressureVisualiser: errors, empty outputs, no
// crashes, and recovery once the input is fixed.
#include "state_support.hpp"

#include <vtkISPH2PressureVisualiser.h>
#include <vtkImageData.h>
#include <vtkStringArray.h>

using isph2test::ErrorCatcher;
using isph2test::hydrostaticSource;

namespace {

/// A deep copy of the hydrostatic source's output, to be spoiled by a test.
vtkSmartPointer<vtkPolyData> goodState() {
  auto s = hydrostaticSource(0.05);
  s->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(s->GetOutput());
  return copy;
}

/// Runs a step on `input` to t = 0.01 and returns the last error message.
std::string stepError(vtkPolyData* input, const char* caseFile = nullptr) {
  vtkNew<vtkISPH2Step> st;
  if (caseFile)
    st->SetCaseFile(caseFile);
  auto catcher = vtkSmartPointer<ErrorCatcher>::New();
  st->AddObserver(vtkCommand::ErrorEvent, catcher);
  st->SetInputData(input);
  st->UpdateTimeStep(0.01);
  CHECK(catcher->count >= 1);
  CHECK(st->GetOutput()->GetNumberOfPoints() == 0);
  return catcher->last;
}

} // namespace

TEST_CASE("step bad input: empty input, missing and mistyped arrays", "[vtk][step]") {
  vtkNew<vtkPolyData> empty;
  CHECK_THAT(stepError(empty, "hydrostatic"), Catch::Contains("no points"));

  auto noKind = goodState();
  noKind->GetPointData()->RemoveArray("kind");
  CHECK_THAT(stepError(noKind), Catch::Contains("no 'kind' point array"));

  auto stringPressure = goodState();
  vtkNew<vtkStringArray> text;
  text->SetName("pressure");
  text->SetNumberOfValues(stringPressure->GetNumberOfPoints());
  stringPressure->GetPointData()->AddArray(text);
  CHECK_THAT(stepError(stringPressure), Catch::Contains("'pressure' is a vtkStringArray"));

  auto scalarVelocity = goodState();
  vtkNew<vtkDoubleArray> v;
  v->SetName("velocity");
  v->SetNumberOfTuples(scalarVelocity->GetNumberOfPoints());
  v->Fill(0.0);
  scalarVelocity->GetPointData()->AddArray(v);
  CHECK_THAT(stepError(scalarVelocity), Catch::Contains("'velocity' has 1 components"));

  auto badKind = goodState();
  badKind->GetPointData()->GetArray("kind")->SetComponent(3, 0, 7.0);
  CHECK_THAT(stepError(badKind), Catch::Contains("'kind' has value 7 at point 3"));
}

TEST_CASE("step bad input: no case, a bad case file, a bad setting", "[vtk][step]") {
  auto noCase = goodState();
  noCase->GetFieldData()->RemoveArray("case_toml");
  CHECK_THAT(stepError(noCase), Catch::Contains("no case"));
  CHECK_THAT(stepError(noCase, "/nonexistent.toml"), Catch::Contains("cannot open the case file"));
  CHECK_THAT(stepError(noCase, "no_such_scene"), Catch::Contains("no such case file"));
  // The lattice of another case: its array sizes are fine, so this one runs.
  vtkNew<vtkISPH2Step> st;
  st->SetInputData(noCase);
  st->SetCaseFile(ISPH2_TEST_CASES_DIR "/hydrostatic.toml");
  st->AddSetting("resolution.dx=0.05");
  st->UpdateTimeStep(0.01);
  CHECK(st->GetOutput()->GetNumberOfPoints() == noCase->GetNumberOfPoints());

  auto catcher = vtkSmartPointer<ErrorCatcher>::New();
  st->AddObserver(vtkCommand::ErrorEvent, catcher);
  st->AddSetting("scheme.nope=1");
  st->UpdateTimeStep(0.02);
  CHECK_THAT(catcher->last, Catch::Contains("unknown key scheme.nope"));
  CHECK(st->GetOutput()->GetNumberOfPoints() == 0);
  st->ClearSettings();
  st->AddSetting("resolution.dx=0.05");
  st->UpdateTimeStep(0.02); // recovers
  CHECK(st->GetOutput()->GetNumberOfPoints() == noCase->GetNumberOfPoints());
}

TEST_CASE("visualiser bad input: empty input, no pressure, no smoothing length",
          "[vtk][visualiser]") {
  auto run = [](vtkPolyData* input) {
    vtkNew<vtkISPH2PressureVisualiser> v;
    auto catcher = vtkSmartPointer<ErrorCatcher>::New();
    v->AddObserver(vtkCommand::ErrorEvent, catcher);
    v->SetInputData(input);
    v->Update();
    CHECK(catcher->count >= 1);
    CHECK(v->GetImageOutput()->GetNumberOfPoints() == 0);
    return catcher->last;
  };
  vtkNew<vtkPolyData> empty;
  CHECK_THAT(run(empty), Catch::Contains("no points"));
  auto noPressure = goodState();
  noPressure->GetPointData()->RemoveArray("pressure");
  CHECK_THAT(run(noPressure), Catch::Contains("'pressure'"));
  auto lattice = isph2test::lattice(5, 5, 0.1);
  for (const char* name : {"pressure", "mass", "density"})
    isph2test::addField(lattice, name, [](double, double) { return 1.0; });
  CHECK_THAT(run(lattice), Catch::Contains("no smoothing length"));
}
