// Helpers for the tests of the state algorithms (vtkISPH2Source, vtkISPH2Step,
// vtkISPH2PressureVisualiser): small cases and exact comparison of outputs.
#pragma once

#include "test_support.hpp"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkISPH2Source.h>
#include <vtkISPH2Step.h>
#include <vtkPointData.h>

#include <catch2/catch.hpp>

#include <string>

namespace isph2test {

/// A source of the hydrostatic tank at dx (0.05: 60 fluid particles, 0.02: 375).
inline vtkSmartPointer<vtkISPH2Source> hydrostaticSource(double dx = 0.05) {
  auto s = vtkSmartPointer<vtkISPH2Source>::New();
  s->SetCaseFile(ISPH2_TEST_CASES_DIR "/hydrostatic.toml");
  s->SetParticleSpacing(dx);
  return s;
}

/// A step filter on a fresh source.
inline vtkSmartPointer<vtkISPH2Step> stepOn(vtkISPH2Source* source) {
  auto st = vtkSmartPointer<vtkISPH2Step>::New();
  st->SetInputConnection(source->GetOutputPort());
  return st;
}

/// A deep copy of an algorithm's output at time t.
template <class Algorithm>
vtkSmartPointer<vtkPolyData> outputAt(Algorithm* a, double t) {
  a->UpdateTimeStep(t);
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(a->GetOutput());
  return copy;
}

inline double fieldValue(vtkPolyData* pd, const char* name) {
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  REQUIRE(a != nullptr);
  return a->GetComponent(0, 0);
}

/// Every point coordinate and every value of every point array equal, bit for bit.
inline void requireIdentical(vtkPolyData* a, vtkPolyData* b) {
  REQUIRE(a->GetNumberOfPoints() > 0);
  REQUIRE(a->GetNumberOfPoints() == b->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i) {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    REQUIRE(p[0] == q[0]);
    REQUIRE(p[1] == q[1]);
  }
  vtkPointData* pa = a->GetPointData();
  REQUIRE(pa->GetNumberOfArrays() == b->GetPointData()->GetNumberOfArrays());
  for (int k = 0; k < pa->GetNumberOfArrays(); ++k) {
    vtkDataArray* x = pa->GetArray(k);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    INFO("array " << x->GetName());
    REQUIRE(y != nullptr);
    REQUIRE(x->GetNumberOfValues() == y->GetNumberOfValues());
    for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
        REQUIRE(x->GetComponent(i, c) == y->GetComponent(i, c));
  }
  REQUIRE(fieldValue(a, "time") == fieldValue(b, "time"));
  REQUIRE(fieldValue(a, "step") == fieldValue(b, "step"));
}

} // namespace isph2test
