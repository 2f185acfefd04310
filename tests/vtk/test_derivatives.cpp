#include "test_support.hpp"

#include <vtkDataObject.h>
#include <vtkISPH2Derivatives.h>
#include <vtkPointData.h>

#include <catch2/catch.hpp>

#include <random>

using isph2test::lattice;

namespace {

// phi = 1 + 2x - 3y + 0.5x^2 + 0.7xy - 1.1y^2: phi_xx = 1, phi_yy = -2.2, phi_xy = 0.7.
double quadratic(double x, double y) {
  return 1.0 + 2.0 * x - 3.0 * y + 0.5 * x * x + 0.7 * x * y - 1.1 * y * y;
}

vtkSmartPointer<vtkPolyData> differentiate(vtkPolyData* input, double dx, int op) {
  vtkNew<vtkISPH2Derivatives> d;
  d->SetInputData(input);
  d->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "phi");
  d->SetParticleSpacing(dx);
  d->SetOperator(op);
  d->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(d->GetOutput());
  return out;
}

/// Checks the derivatives of `quadratic` at the points at least `margin` from the edges.
void checkInterior(vtkPolyData* out, double lo, double hi, double tol) {
  vtkDataArray* g = out->GetPointData()->GetArray("phi_gradient");
  vtkDataArray* h = out->GetPointData()->GetArray("phi_hessian");
  vtkDataArray* l = out->GetPointData()->GetArray("phi_laplacian");
  REQUIRE(g != nullptr);
  REQUIRE(h != nullptr);
  REQUIRE(l != nullptr);
  REQUIRE(g->GetNumberOfComponents() == 3);
  REQUIRE(h->GetNumberOfComponents() == 3);
  int checked = 0;
  for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k) {
    double p[3];
    out->GetPoint(k, p);
    if (p[0] < lo || p[0] > hi || p[1] < lo || p[1] > hi)
      continue;
    INFO("point " << k << " at (" << p[0] << ", " << p[1] << ")");
    CHECK(g->GetComponent(k, 0) == Approx(2.0 + p[0] + 0.7 * p[1]).margin(tol));
    CHECK(g->GetComponent(k, 1) == Approx(-3.0 + 0.7 * p[0] - 2.2 * p[1]).margin(tol));
    CHECK(g->GetComponent(k, 2) == 0.0);
    CHECK(h->GetComponent(k, 0) == Approx(1.0).margin(tol));
    CHECK(h->GetComponent(k, 1) == Approx(-2.2).margin(tol));
    CHECK(h->GetComponent(k, 2) == Approx(0.7).margin(tol));
    CHECK(l->GetComponent(k, 0) == Approx(-1.2).margin(tol));
    ++checked;
  }
  CHECK(checked > 0);
}

} // namespace

TEST_CASE("derivatives: SPH(2) is exact for a quadratic field in the interior", "[vtk]") {
  const int n = 16;
  const double dx = 0.1;
  auto input = lattice(n, n, dx);
  isph2test::addField(input, "phi", quadratic);
  auto out = differentiate(input, dx, vtkISPH2Derivatives::SPH2);
  REQUIRE(out->GetNumberOfPoints() == n * n);
  // Support 2h = 2.6 dx: points 3 rows in have a full support.
  checkInterior(out, 3 * dx, (n - 4) * dx, 1e-8);
  CHECK(out->GetPointData()->GetArray("phi") != nullptr);
  auto names = out->GetPointData()->GetArray("phi_hessian");
  CHECK(std::string(names->GetComponentName(0)) == "xx");
  CHECK(std::string(names->GetComponentName(2)) == "xy");
}

TEST_CASE("derivatives: SPH(2) stays exact on a perturbed lattice", "[vtk]") {
  const int n = 16;
  const double dx = 0.1;
  auto input = lattice(n, n, dx);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.1 * dx, 0.1 * dx);
  for (vtkIdType k = 0; k < input->GetNumberOfPoints(); ++k) {
    double p[3];
    input->GetPoint(k, p);
    input->GetPoints()->SetPoint(k, p[0] + jitter(rng), p[1] + jitter(rng), 0.0);
  }
  isph2test::addField(input, "phi", quadratic);
  auto out = differentiate(input, dx, vtkISPH2Derivatives::SPH2);
  checkInterior(out, 3.5 * dx, (n - 4.5) * dx, 1e-8);
}

TEST_CASE("derivatives: corrected gradient is exact for a linear field", "[vtk]") {
  const int n = 12;
  const double dx = 0.1;
  auto input = lattice(n, n, dx);
  isph2test::addField(input, "phi", [](double x, double y) { return 3.0 * x - 2.0 * y; });
  auto out = differentiate(input, dx, vtkISPH2Derivatives::CORRECTED);
  vtkDataArray* g = out->GetPointData()->GetArray("phi_gradient");
  REQUIRE(g != nullptr);
  for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k) {
    CHECK(g->GetComponent(k, 0) == Approx(3.0).margin(1e-9));
    CHECK(g->GetComponent(k, 1) == Approx(-2.0).margin(1e-9));
  }
  auto standard = differentiate(input, dx, vtkISPH2Derivatives::STANDARD);
  CHECK(standard->GetPointData()->GetArray("phi_laplacian") != nullptr);
}

TEST_CASE("derivatives: defaults and re-execution", "[vtk]") {
  vtkNew<vtkISPH2Derivatives> d;
  CHECK(d->GetOperator() == vtkISPH2Derivatives::SPH2);
  CHECK(std::string(d->GetOperatorAsString()) == "sph2");
  CHECK(d->GetHOverDx() == 1.3);

  auto input = lattice(10, 10, 0.1);
  isph2test::addField(input, "phi", quadratic);
  d->SetInputData(input);
  d->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "phi");
  d->SetParticleSpacing(0.1);
  d->Update();
  vtkNew<vtkPolyData> first;
  first->DeepCopy(d->GetOutput());
  d->SetOperatorToStandard();
  d->Update();
  d->SetOperatorToSPH2();
  d->Update();
  for (const char* name : {"phi_gradient", "phi_hessian", "phi_laplacian"}) {
    vtkDataArray* a = first->GetPointData()->GetArray(name);
    vtkDataArray* b = d->GetOutput()->GetPointData()->GetArray(name);
    REQUIRE(a != nullptr);
    REQUIRE(b != nullptr);
    for (vtkIdType k = 0; k < a->GetNumberOfTuples(); ++k)
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
        REQUIRE(a->GetComponent(k, c) == b->GetComponent(k, c));
  }
}
