#include "test_support.hpp"

#include <vtkFieldData.h>
#include <vtkISPH2FreeSurfaceDetector.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>

#include <catch2/catch.hpp>

using isph2test::lattice;

namespace {

vtkSmartPointer<vtkPolyData> detect(vtkPolyData* input, double dx) {
  vtkNew<vtkISPH2FreeSurfaceDetector> detector;
  detector->SetInputData(input);
  detector->SetParticleSpacing(dx);
  detector->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(detector->GetOutput());
  return out;
}

bool onOuterRow(int i, int j, int n) { return i == 0 || j == 0 || i == n - 1 || j == n - 1; }

} // namespace

TEST_CASE("detector: square lattice patch, outer row flagged and interior not", "[vtk]") {
  const int n = 12;
  const double dx = 0.1;
  auto input = lattice(n, n, dx);
  auto out = detect(input, dx);
  REQUIRE(out->GetNumberOfPoints() == n * n);
  vtkDataArray* fs = out->GetPointData()->GetArray("free_surface");
  REQUIRE(fs != nullptr);
  REQUIRE(out->GetPointData()->GetArray("det_L") != nullptr);
  REQUIRE(out->GetPointData()->GetArray("lambda_min") != nullptr);
  vtkDataArray* normal = out->GetPointData()->GetArray("surface_normal");
  REQUIRE(normal != nullptr);
  REQUIRE(normal->GetNumberOfComponents() == 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const vtkIdType k = i * n + j;
      INFO("column " << i << ", row " << j);
      CHECK(fs->GetComponent(k, 0) == (onOuterRow(i, j, n) ? 1.0 : 0.0));
      CHECK(normal->GetComponent(k, 2) == 0.0);
    }
  // Normals point outwards on the edges (middle of each edge).
  CHECK(normal->GetComponent(0 * n + n / 2, 0) < -0.9);
  CHECK(normal->GetComponent((n - 1) * n + n / 2, 0) > 0.9);
  CHECK(normal->GetComponent((n / 2) * n + 0, 1) < -0.9);
  auto* count = vtkIdTypeArray::SafeDownCast(out->GetFieldData()->GetArray("surface_count"));
  REQUIRE(count != nullptr);
  CHECK(count->GetValue(0) == 4 * (n - 1));
}

TEST_CASE("detector: output is a shallow copy of the input plus the new arrays", "[vtk]") {
  auto input = lattice(8, 8, 0.05);
  isph2test::addField(input, "pressure", [](double x, double y) { return x + y; });
  auto out = detect(input, 0.05);
  CHECK(out->GetPointData()->GetArray("pressure") != nullptr);
  CHECK(out->GetPoints()->GetData() == input->GetPoints()->GetData());
  CHECK(input->GetPointData()->GetArray("free_surface") == nullptr); // input untouched
}

TEST_CASE("detector: a volume array and a smoothing length replace the spacing", "[vtk]") {
  const double dx = 0.1;
  auto input = lattice(10, 10, dx);
  isph2test::addField(input, "volume", [dx](double, double) { return dx * dx; });
  vtkNew<vtkISPH2FreeSurfaceDetector> detector;
  detector->SetInputData(input);
  detector->SetSmoothingLength(1.3 * dx);
  detector->Update();
  CHECK(detector->GetSurfaceCount() == 36);
}

TEST_CASE("detector: defaults are the core's", "[vtk]") {
  vtkNew<vtkISPH2FreeSurfaceDetector> d;
  CHECK(d->GetParticleSpacing() == 0.0);
  CHECK(d->GetSmoothingLength() == 0.0);
  CHECK(d->GetHOverDx() == 1.3);
  CHECK(std::string(d->GetKernelAsString()) == "wendland_c2");
  CHECK(std::string(d->GetMethodAsString()) == "marrone+det");
  CHECK(d->GetLambdaSurface() == 0.2);
  CHECK(d->GetLambdaInterior() == 0.75);
  CHECK(d->GetDetSurface() == 0.6);
  CHECK(d->GetScanRadiusFactor() == Approx(1.0 / 3.0));
  d->SetKernelByName("quintic_spline");
  CHECK(d->GetKernel() == vtkISPH2FreeSurfaceDetector::QUINTIC_SPLINE);
}

TEST_CASE("detector: re-executing the pipeline gives identical results", "[vtk]") {
  auto input = lattice(9, 7, 0.1);
  vtkNew<vtkISPH2FreeSurfaceDetector> detector;
  detector->SetInputData(input);
  detector->SetParticleSpacing(0.1);
  detector->Update();
  vtkNew<vtkPolyData> first;
  first->DeepCopy(detector->GetOutput());
  detector->SetMethodToDet(); // change a parameter, then change it back
  detector->Update();
  detector->SetMethodToMarroneDet();
  detector->Modified();
  detector->Update();
  vtkPolyData* again = detector->GetOutput();
  for (const char* name : {"free_surface", "det_L", "lambda_min", "surface_normal"}) {
    vtkDataArray* a = first->GetPointData()->GetArray(name);
    vtkDataArray* b = again->GetPointData()->GetArray(name);
    REQUIRE(a != nullptr);
    REQUIRE(b != nullptr);
    for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
      REQUIRE(a->GetComponent(k / a->GetNumberOfComponents(), k % a->GetNumberOfComponents()) ==
              b->GetComponent(k / b->GetNumberOfComponents(), k % b->GetNumberOfComponents()));
  }
}
