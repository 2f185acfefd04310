// Bad input reports an error (vtkCommand::ErrorEvent), leaves an empty output and never
// crashes.
#include "test_support.hpp"

#include <vtkDataObject.h>
#include <vtkISPH2Derivatives.h>
#include <vtkISPH2FreeSurfaceDetector.h>
#include <vtkPointData.h>

#include <catch2/catch.hpp>

#include <limits>

using isph2test::ErrorCatcher;
using isph2test::lattice;

namespace {

/// Runs `filter` on `input` and returns the error messages it emitted.
template <class Filter>
vtkSmartPointer<ErrorCatcher> runCatching(Filter* filter, vtkPolyData* input) {
  auto catcher = vtkSmartPointer<ErrorCatcher>::New();
  filter->AddObserver(vtkCommand::ErrorEvent, catcher);
  filter->SetInputData(input);
  filter->Update();
  return catcher;
}

vtkSmartPointer<vtkPolyData> withPhi(vtkSmartPointer<vtkPolyData> pd) {
  isph2test::addField(pd, "phi", [](double x, double y) { return x * y; });
  return pd;
}

} // namespace

TEST_CASE("bad input: no points", "[vtk]") {
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkISPH2FreeSurfaceDetector> detector;
  detector->SetParticleSpacing(0.1);
  auto caught = runCatching(detector.Get(), empty);
  CHECK(caught->count >= 1);
  CHECK_THAT(caught->last, Catch::Contains("no points"));
  CHECK(detector->GetOutput()->GetNumberOfPoints() == 0);

  vtkNew<vtkISPH2Derivatives> deriv;
  deriv->SetParticleSpacing(0.1);
  caught = runCatching(deriv.Get(), empty);
  CHECK(caught->count >= 1);
  CHECK(deriv->GetOutput()->GetNumberOfPoints() == 0);
}

TEST_CASE("bad input: zero spacing and no volume array", "[vtk]") {
  vtkNew<vtkISPH2FreeSurfaceDetector> detector;
  auto caught = runCatching(detector.Get(), lattice(5, 5, 0.1));
  CHECK(caught->count >= 1);
  CHECK_THAT(caught->last, Catch::Contains("ParticleSpacing = 0"));
  CHECK(detector->GetOutput()->GetNumberOfPoints() == 0);
  CHECK(detector->GetSurfaceCount() == 0);
}

TEST_CASE("bad input: NaN coordinates", "[vtk]") {
  auto input = lattice(5, 5, 0.1);
  input->GetPoints()->SetPoint(7, std::numeric_limits<double>::quiet_NaN(), 0.2, 0.0);
  vtkNew<vtkISPH2FreeSurfaceDetector> detector;
  detector->SetParticleSpacing(0.1);
  auto caught = runCatching(detector.Get(), input);
  CHECK(caught->count >= 1);
  CHECK_THAT(caught->last, Catch::Contains("point 7") && Catch::Contains("non-finite"));
  CHECK(detector->GetOutput()->GetNumberOfPoints() == 0);

  vtkNew<vtkISPH2Derivatives> deriv;
  deriv->SetParticleSpacing(0.1);
  deriv->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "phi");
  caught = runCatching(deriv.Get(), withPhi(input));
  CHECK(caught->count >= 1);
  CHECK(deriv->GetOutput()->GetNumberOfPoints() == 0);
}

TEST_CASE("bad input: missing or non-scalar array for the derivatives", "[vtk]") {
  vtkNew<vtkISPH2Derivatives> deriv;
  deriv->SetParticleSpacing(0.1);
  deriv->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nope");
  auto caught = runCatching(deriv.Get(), withPhi(lattice(5, 5, 0.1)));
  CHECK(caught->count >= 1);
  CHECK_THAT(caught->last, Catch::Contains("'nope'"));
  CHECK(deriv->GetOutput()->GetNumberOfPoints() == 0);

  auto input = lattice(5, 5, 0.1);
  vtkNew<vtkDoubleArray> vec;
  vec->SetName("vec");
  vec->SetNumberOfComponents(3);
  vec->SetNumberOfTuples(input->GetNumberOfPoints());
  vec->Fill(1.0);
  input->GetPointData()->AddArray(vec);
  vtkNew<vtkISPH2Derivatives> deriv2;
  deriv2->SetParticleSpacing(0.1);
  deriv2->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "vec");
  caught = runCatching(deriv2.Get(), input);
  CHECK(caught->count >= 1);
  CHECK_THAT(caught->last, Catch::Contains("3 components"));
  CHECK(deriv2->GetOutput()->GetNumberOfPoints() == 0);
}

TEST_CASE("bad input: inconsistent thresholds are caught from the core", "[vtk]") {
  vtkNew<vtkISPH2FreeSurfaceDetector> detector;
  detector->SetParticleSpacing(0.1);
  detector->SetLambdaSurface(0.9);
  detector->SetLambdaInterior(0.5); // below LambdaSurface: the core throws
  auto caught = runCatching(detector.Get(), lattice(5, 5, 0.1));
  CHECK(caught->count >= 1);
  CHECK_THAT(caught->last, Catch::Contains("lambda_interior"));
  CHECK(detector->GetOutput()->GetNumberOfPoints() == 0);
}

TEST_CASE("bad input: a filter recovers once the input is fixed", "[vtk]") {
  vtkNew<vtkISPH2FreeSurfaceDetector> detector;
  auto caught = runCatching(detector.Get(), lattice(6, 6, 0.1));
  CHECK(caught->count >= 1);
  detector->SetParticleSpacing(0.1);
  detector->Update();
  CHECK(detector->GetOutput()->GetNumberOfPoints() == 36);
  CHECK(detector->GetSurfaceCount() == 20);
}
