// Small inputs and an error catcher shared by the VTK filter tests.
#pragma once

#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace isph2test {

/// An nx x ny square lattice of spacing dx, lower-left corner at the origin, z = 0.
/// Point index = i * ny + j for column i and row j.
inline vtkSmartPointer<vtkPolyData> lattice(int nx, int ny, double dx) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      points->InsertNextPoint(i * dx, j * dx, 0.0);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  return pd;
}

/// Adds a one-component point array f(x, y).
inline void addField(vtkPolyData* pd, const char* name,
                     const std::function<double(double, double)>& f) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(pd->GetNumberOfPoints());
  for (vtkIdType k = 0; k < pd->GetNumberOfPoints(); ++k) {
    double p[3];
    pd->GetPoint(k, p);
    a->SetValue(k, f(p[0], p[1]));
  }
  pd->GetPointData()->AddArray(a);
}

/// Records the ErrorEvents an object emits (VTK then prints nothing).
class ErrorCatcher : public vtkCommand {
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* callData) override {
    ++count;
    if (callData)
      last = static_cast<const char*>(callData);
  }
  int count = 0;
  std::string last;
};

} // namespace isph2test
