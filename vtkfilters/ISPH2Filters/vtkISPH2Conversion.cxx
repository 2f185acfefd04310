#include "vtkISPH2Conversion.h"

#include "vtkISPH2PointCloudAlgorithm.h"

#include "particles/fields.hpp"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <cmath>
#include <sstream>

namespace isph2vtk
{
namespace
{
// The core's kernel names (isph2::makeKernel), in KernelType order.
constexpr std::array<const char*, 3> KernelNames = { "wendland_c2", "cubic_spline",
  "quintic_spline" };

std::string CheckSpacing(const isph2::PointCloudSettings& s, bool hasVolume)
{
  std::ostringstream msg;
  if (!hasVolume && !(s.spacing > 0.0))
  {
    msg << "ParticleSpacing = " << s.spacing << " but the input has no '" << isph2::field::volume
        << "' point array: set ParticleSpacing > 0 (particle volumes are then spacing^2)";
  }
  else if (!(s.h() > 0.0))
  {
    msg << "SmoothingLength = " << s.smoothing_length << ", ParticleSpacing = " << s.spacing
        << " and HOverDx = " << s.h_over_dx
        << " give no smoothing length: set SmoothingLength > 0, or ParticleSpacing > 0 and"
           " HOverDx > 0";
  }
  return msg.str();
}
} // namespace

int KernelIndex(const std::string& name)
{
  for (std::size_t i = 0; i < KernelNames.size(); ++i)
  {
    if (name == KernelNames[i])
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

const char* KernelName(int index)
{
  return index >= 0 && index < static_cast<int>(KernelNames.size()) ? KernelNames[index] : "";
}

std::string ReadScalarArray(vtkDataArray* array, vtkIdType count, std::vector<double>& out)
{
  std::ostringstream msg;
  if (array->GetNumberOfComponents() != 1)
  {
    msg << "point array '" << (array->GetName() ? array->GetName() : "(unnamed)") << "' has "
        << array->GetNumberOfComponents() << " components; a scalar (1 component) is needed";
    return msg.str();
  }
  if (array->GetNumberOfTuples() != count)
  {
    msg << "point array '" << array->GetName() << "' has " << array->GetNumberOfTuples()
        << " values for " << count << " points";
    return msg.str();
  }
  out.resize(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    out[static_cast<std::size_t>(i)] = array->GetComponent(i, 0);
  }
  return {};
}

std::string ReadPositions(vtkPolyData* input, std::vector<isph2::Vec2>& out)
{
  const vtkIdType n = input->GetNumberOfPoints();
  out.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
    {
      std::ostringstream msg;
      msg << "point " << i << " has a non-finite coordinate (" << p[0] << ", " << p[1] << ")";
      return msg.str();
    }
    out[static_cast<std::size_t>(i)] = isph2::Vec2(p[0], p[1]);
  }
  return {};
}

std::string ReadPointCloud(vtkISPH2PointCloudAlgorithm* self, vtkPolyData* input,
  PointCloud& cloud)
{
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n == 0)
  {
    return "the input has no points (number of points = 0)";
  }
  std::string positions = ReadPositions(input, cloud.positions);
  if (!positions.empty())
  {
    return positions;
  }
  cloud.volume.clear();
  if (vtkDataArray* v = input->GetPointData()->GetArray(isph2::field::volume))
  {
    std::string err = ReadScalarArray(v, n, cloud.volume);
    if (!err.empty())
    {
      return err;
    }
  }
  isph2::PointCloudSettings& s = cloud.settings;
  s.kernel = KernelName(self->GetKernel());
  s.spacing = self->GetParticleSpacing();
  s.smoothing_length = self->GetSmoothingLength();
  s.h_over_dx = self->GetHOverDx();
  return CheckSpacing(s, !cloud.volume.empty());
}

void AddVectorArray(vtkFieldData* fd, const char* name, const std::vector<isph2::Vec2>& values)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetTuple3(static_cast<vtkIdType>(i), values[i].x(), values[i].y(), 0.0);
  }
  fd->AddArray(a);
}

void AddHessianArray(vtkFieldData* fd, const char* name,
  const std::vector<Eigen::Vector3d>& values)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetComponentName(0, "xx");
  a->SetComponentName(1, "yy");
  a->SetComponentName(2, "xy");
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetTuple3(static_cast<vtkIdType>(i), values[i][0], values[i][1], values[i][2]);
  }
  fd->AddArray(a);
}

void AddScalarArray(vtkFieldData* fd, const char* name, const std::vector<double>& values)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  fd->AddArray(a);
}

void SetFieldCount(vtkFieldData* fd, const char* name, std::size_t value)
{
  auto a = vtkSmartPointer<vtkIdTypeArray>::New();
  a->SetName(name);
  a->InsertNextValue(static_cast<vtkIdType>(value));
  fd->AddArray(a); // replaces an array of the same name
}

} // namespace isph2vtk
