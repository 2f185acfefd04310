#include "vtkISPH2StateConversion.h"

#include "vtkISPH2Conversion.h"

#include "particles/fields.hpp"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>

namespace isph2vtk
{
namespace
{
namespace field = isph2::field;

template <class ArrayT, class T>
void AddArray(vtkPointData* pd, const char* name, const std::vector<T>& values)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), static_cast<typename ArrayT::ValueType>(values[i]));
  }
  pd->AddArray(a);
}

void AddVectors(vtkPointData* pd, const char* name, const std::vector<isph2::Vec2>& values)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  double* out = a->GetPointer(0);
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    out[3 * i] = values[i].x();
    out[3 * i + 1] = values[i].y();
    out[3 * i + 2] = 0.0;
  }
  pd->AddArray(a);
}

template <class ArrayT>
void SetFieldValue(vtkFieldData* fd, const char* name, typename ArrayT::ValueType value)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a); // replaces an array of the same name
}

void SetFieldString(vtkFieldData* fd, const char* name, const std::string& value)
{
  auto a = vtkSmartPointer<vtkStringArray>::New();
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

/// The point array `name` as a numeric array of `components` components (2 also accepted
/// for 3-component vectors), or a message saying why not.
std::string FindArray(vtkPolyData* input, const char* name, int components, bool required,
  vtkDataArray*& out)
{
  out = nullptr;
  std::ostringstream msg;
  vtkAbstractArray* abstract = input->GetPointData()->GetAbstractArray(name);
  if (!abstract)
  {
    if (required)
    {
      msg << "the input has no '" << name << "' point array (a solver state needs velocity,"
          << " pressure, density, volume, mass and kind)";
    }
    return msg.str();
  }
  out = vtkDataArray::SafeDownCast(abstract);
  const int nc = abstract->GetNumberOfComponents();
  if (!out)
  {
    msg << "point array '" << name << "' is a " << abstract->GetClassName()
        << "; a numeric array is needed";
  }
  else if (!(nc == components || (components == 3 && nc == 2)))
  {
    msg << "point array '" << name << "' has " << nc << " components; "
        << (components == 1 ? "a scalar (1 component)" : "a vector (2 or 3 components)")
        << " is needed";
  }
  else if (abstract->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    msg << "point array '" << name << "' has " << abstract->GetNumberOfTuples()
        << " values for " << input->GetNumberOfPoints() << " points";
  }
  return msg.str();
}

template <class T>
std::string ReadScalars(vtkPolyData* input, const char* name, bool required, std::vector<T>& out)
{
  vtkDataArray* a = nullptr;
  std::string err = FindArray(input, name, 1, required, a);
  out.assign(static_cast<std::size_t>(input->GetNumberOfPoints()), T{});
  if (err.empty() && a)
  {
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      out[static_cast<std::size_t>(i)] = static_cast<T>(a->GetComponent(i, 0));
    }
  }
  return err;
}

std::string ReadVectors(vtkPolyData* input, const char* name, bool required,
  std::vector<isph2::Vec2>& out)
{
  vtkDataArray* a = nullptr;
  std::string err = FindArray(input, name, 3, required, a);
  out.assign(static_cast<std::size_t>(input->GetNumberOfPoints()), isph2::Vec2::Zero());
  if (err.empty() && a)
  {
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      out[static_cast<std::size_t>(i)] = isph2::Vec2(a->GetComponent(i, 0), a->GetComponent(i, 1));
    }
  }
  return err;
}

std::string ReadKinds(vtkPolyData* input, std::vector<isph2::Kind>& out)
{
  std::vector<double> raw;
  std::string err = ReadScalars(input, field::kind, true, raw);
  out.resize(raw.size());
  for (std::size_t i = 0; err.empty() && i < raw.size(); ++i)
  {
    if (!(raw[i] == 0.0 || raw[i] == 1.0 || raw[i] == 2.0 || raw[i] == 3.0))
    {
      std::ostringstream msg;
      msg << "point array 'kind' has value " << raw[i] << " at point " << i
          << " (0 fluid, 1 wall, 2 dummy or 3 piston expected)";
      return msg.str();
    }
    out[i] = static_cast<isph2::Kind>(static_cast<int>(raw[i]));
  }
  return err;
}

double FieldValue(vtkPolyData* input, const char* name, double fallback)
{
  vtkDataArray* a = input->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : fallback;
}

} // namespace

void WriteState(const isph2::ParticleSet& state, vtkPolyData* output)
{
  output->Initialize();
  const auto n = static_cast<vtkIdType>(state.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto* xyz = static_cast<double*>(points->GetVoidPointer(0));
  for (std::size_t i = 0; i < state.size(); ++i)
  {
    xyz[3 * i] = state.position[i].x();
    xyz[3 * i + 1] = state.position[i].y();
    xyz[3 * i + 2] = 0.0;
  }
  output->SetPoints(points);

  // One vertex per particle, built as offsets/connectivity rather than n insertions.
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(n + 1);
  std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + n + 1, vtkIdType{ 0 });
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfTuples(n);
  std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkIdType{ 0 });
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, connectivity);
  output->SetVerts(verts);

  vtkPointData* pd = output->GetPointData();
  AddVectors(pd, field::velocity, state.velocity);
  AddArray<vtkDoubleArray>(pd, field::pressure, state.pressure);
  AddArray<vtkDoubleArray>(pd, field::density, state.density);
  AddArray<vtkDoubleArray>(pd, field::volume, state.volume);
  AddArray<vtkDoubleArray>(pd, field::mass, state.mass);
  AddArray<vtkIntArray>(pd, field::kind, state.kind);
  AddArray<vtkUnsignedCharArray>(pd, field::free_surface, state.free_surface);
  AddArray<vtkDoubleArray>(pd, field::det_L, state.det_L);
  AddArray<vtkDoubleArray>(pd, field::lambda_min, state.lambda_min);
  AddVectors(pd, field::surface_normal, state.surface_normal);
  pd->SetActiveScalars(field::pressure);
  pd->SetActiveVectors(field::velocity);

  vtkFieldData* fd = output->GetFieldData();
  SetFieldValue<vtkDoubleArray>(fd, field::time, state.time);
  SetFieldValue<vtkTypeInt64Array>(fd, field::step, state.step);
  SetFieldValue<vtkDoubleArray>(fd, field::dt, state.dt);
}

void WriteCaseFieldData(const isph2::CaseDefinition& def, const std::string& toml,
  vtkPolyData* output)
{
  vtkFieldData* fd = output->GetFieldData();
  SetFieldString(fd, extra::case_toml, toml);
  SetFieldString(fd, extra::case_name, def.name);
  SetFieldValue<vtkDoubleArray>(fd, extra::particle_spacing, def.dx);
  SetFieldValue<vtkDoubleArray>(fd, extra::smoothing_length, def.scheme.h_over_dx * def.dx);
  SetFieldValue<vtkDoubleArray>(fd, extra::reference_density, def.physics.density);
  fd->RemoveArray(extra::gravity);
  if (def.physics.gravity)
  {
    auto g = vtkSmartPointer<vtkDoubleArray>::New();
    g->SetName(extra::gravity);
    g->SetNumberOfComponents(3);
    g->InsertNextTuple3(def.physics.gravity->x(), def.physics.gravity->y(), 0.0);
    fd->AddArray(g);
  }
}

std::string ReadState(vtkPolyData* input, isph2::ParticleSet& s)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return "the input has no points (number of points = 0)";
  }
  std::string err = isph2vtk::ReadPositions(input, s.position);
  const auto check = [&err](std::string e) {
    if (err.empty())
    {
      err = std::move(e);
    }
  };
  check(ReadVectors(input, field::velocity, true, s.velocity));
  check(ReadScalars(input, field::pressure, true, s.pressure));
  check(ReadScalars(input, field::density, true, s.density));
  check(ReadScalars(input, field::volume, true, s.volume));
  check(ReadScalars(input, field::mass, true, s.mass));
  check(ReadKinds(input, s.kind));
  check(ReadScalars(input, field::free_surface, false, s.free_surface));
  check(ReadScalars(input, field::det_L, false, s.det_L));
  check(ReadScalars(input, field::lambda_min, false, s.lambda_min));
  check(ReadVectors(input, field::surface_normal, false, s.surface_normal));
  // Readers that do not know the contract's field data (H5PartReader) still say the time.
  vtkInformation* info = input->GetInformation();
  const double dataTime = info && info->Has(vtkDataObject::DATA_TIME_STEP())
    ? info->Get(vtkDataObject::DATA_TIME_STEP())
    : 0.0;
  s.time = FieldValue(input, field::time, dataTime);
  s.step = static_cast<std::int64_t>(FieldValue(input, field::step, 0.0));
  s.dt = FieldValue(input, field::dt, 0.0);
  return err;
}

std::string ReadCaseToml(vtkPolyData* input)
{
  auto* a = input ? vtkStringArray::SafeDownCast(
                      input->GetFieldData()->GetAbstractArray(extra::case_toml))
                  : nullptr;
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
}

std::string ResolveCasePath(const std::string& name)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (name.empty())
  {
    return {};
  }
  if (fs::is_regular_file(name, ec))
  {
    return name;
  }
  const bool bare = name.find('/') == std::string::npos && fs::path(name).extension().empty();
  if (!bare)
  {
    return name; // the loader's message says why it cannot be read
  }
  const fs::path builtin = fs::path(ISPH2_CASES_DIR) / (name + ".toml");
  return fs::is_regular_file(builtin, ec) ? builtin.string() : std::string();
}

std::size_t StateBytes(const isph2::ParticleSet& s)
{
  const auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return sizeof(s) + bytes(s.position) + bytes(s.velocity) + bytes(s.pressure) +
    bytes(s.density) + bytes(s.volume) + bytes(s.mass) + bytes(s.kind) + bytes(s.free_surface) +
    bytes(s.det_L) + bytes(s.lambda_min) + bytes(s.surface_normal);
}

} // namespace isph2vtk
