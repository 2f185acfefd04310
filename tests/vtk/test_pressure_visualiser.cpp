// vtkISPH2PressureVisualiser on the hydrostatic tank at rest (t = 0: the exact hydrostatic
// pressure) and on the rotating square (no gravity).
#include "state_support.hpp"

#include <vtkISPH2PressureVisualiser.h>
#include <vtkImageData.h>

#include <cmath>

using isph2test::hydrostaticSource;

TEST_CASE("visualiser: hydrostatic pressure, mask, derived arrays and isobars",
          "[vtk][visualiser]") {
  auto s = hydrostaticSource(0.02);
  vtkNew<vtkISPH2PressureVisualiser> v;
  v->SetInputConnection(s->GetOutputPort());
  v->SetResolution(51, 41);
  v->SetBounds(0.0, 0.5, 0.0, 0.4);
  v->Update();
  vtkImageData* im = v->GetImageOutput();
  REQUIRE(im->GetNumberOfPoints() == 51 * 41);
  vtkPointData* pd = im->GetPointData();
  vtkDataArray* p = pd->GetArray("pressure");
  vtkDataArray* mask = pd->GetArray("fluid_mask");
  vtkDataArray* shepard = pd->GetArray("shepard_sum");
  vtkDataArray* normalised = pd->GetArray("pressure_normalised");
  vtkDataArray* deviation = pd->GetArray("hydrostatic_deviation");
  REQUIRE(p != nullptr);
  REQUIRE(mask != nullptr);
  REQUIRE(shepard != nullptr);
  REQUIRE(normalised != nullptr);
  REQUIRE(deviation != nullptr);
  CHECK(isph2test::fieldValue(reinterpret_cast<vtkPolyData*>(im), "depth") == Approx(0.3));
  const double rhogH = 1000.0 * 9.81 * 0.3;
  int interior = 0;
  for (vtkIdType i = 0; i < im->GetNumberOfPoints(); ++i) {
    double x[3];
    im->GetPoint(i, x);
    if (x[1] > 0.34) { // well above the water: not fluid
      REQUIRE(mask->GetComponent(i, 0) == 0.0);
      REQUIRE(std::isnan(p->GetComponent(i, 0)));
    }
    const bool inside = x[0] > 0.06 && x[0] < 0.44 && x[1] > 0.06 && x[1] < 0.24;
    if (!inside)
      continue;
    ++interior;
    INFO("at (" << x[0] << ", " << x[1] << ")");
    REQUIRE(mask->GetComponent(i, 0) == 1.0);
    CHECK(shepard->GetComponent(i, 0) == Approx(1.0).margin(0.02)); // volumes are m / rho
    CHECK(p->GetComponent(i, 0) == Approx(1000.0 * 9.81 * (0.3 - x[1])).margin(0.01 * rhogH));
    CHECK(std::abs(deviation->GetComponent(i, 0)) < 0.01 * rhogH);
    CHECK(normalised->GetComponent(i, 0) == Approx(1.0 - x[1] / 0.3).margin(0.01));
  }
  CHECK(interior > 100);

  vtkPolyData* iso = v->GetIsobarOutput();
  REQUIRE(iso->GetNumberOfCells() > 0);
  vtkDataArray* isoP = iso->GetPointData()->GetArray("pressure");
  REQUIRE(isoP != nullptr);
  // Hydrostatic isobars are horizontal: each isobar's points lie at one height.
  for (vtkIdType i = 0; i < iso->GetNumberOfPoints(); ++i) {
    double x[3];
    iso->GetPoint(i, x);
    if (x[0] > 0.06 && x[0] < 0.44 && x[1] > 0.06)
      CHECK(x[1] == Approx(0.3 - isoP->GetComponent(i, 0) / 9810.0).margin(0.01));
  }
}

TEST_CASE("visualiser: defaults, no gravity, re-execution", "[vtk][visualiser]") {
  vtkNew<vtkISPH2PressureVisualiser> v;
  CHECK(v->GetResolution()[0] == 200);
  CHECK(v->GetKernel() == vtkISPH2PressureVisualiser::QUINTIC);
  CHECK(std::string(v->GetKernelAsString()) == "quintic");
  CHECK(v->GetShepardThreshold() == 0.5);
  CHECK(v->GetFluidOnly() == 1);
  CHECK(v->GetNumberOfIsobars() == 10);

  vtkNew<vtkISPH2Source> s;
  s->SetCaseFile("rotating_square");
  s->SetParticleSpacing(0.05);
  v->SetInputConnection(s->GetOutputPort());
  v->SetResolution(30, 30);
  v->SetKernel(vtkISPH2PressureVisualiser::CUBIC);
  v->Update();
  vtkPointData* pd = v->GetImageOutput()->GetPointData();
  REQUIRE(pd->GetArray("pressure") != nullptr);
  CHECK(pd->GetArray("pressure_normalised") == nullptr); // no gravity
  CHECK(pd->GetArray("hydrostatic_deviation") == nullptr);
  // The centre pressure of the series solution is negative (-147 Pa at omega = 1).
  const vtkIdType centre = v->GetImageOutput()->FindPoint(0.0, 0.0, 0.0);
  CHECK(pd->GetArray("pressure")->GetComponent(centre, 0) < -100.0);
  vtkNew<vtkImageData> first;
  first->DeepCopy(v->GetImageOutput());
  v->Modified();
  v->Update();
  vtkDataArray* a = first->GetPointData()->GetArray("pressure");
  vtkDataArray* b = v->GetImageOutput()->GetPointData()->GetArray("pressure");
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) {
    const double x = a->GetComponent(i, 0), y = b->GetComponent(i, 0);
    REQUIRE(((std::isnan(x) && std::isnan(y)) || x == y));
  }
}
