// Private to ISPH2::Filters (not wrapped, not installed): moving a vtkPolyData point cloud
// into the core's types and the core's results back into VTK arrays. Core types live here
// so that the public, wrapped headers never see them.
#ifndef vtkISPH2Conversion_h
#define vtkISPH2Conversion_h

#include "pointcloud/point_cloud.hpp"

#include "vtkType.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkISPH2PointCloudAlgorithm;
class vtkPolyData;

namespace isph2vtk
{

/// The particles of a point cloud, ready for the core.
struct PointCloud
{
  std::vector<isph2::Vec2> positions;
  std::vector<double> volume; ///< empty: the core uses spacing^2
  isph2::PointCloudSettings settings;
};

/// Index of a kernel name in the KernelType order, -1 if unknown.
int KernelIndex(const std::string& name);
/// Name of a KernelType, or "" when out of range.
const char* KernelName(int index);

/// Reads positions (x, y), the optional `volume` array and the algorithm's parameters.
/// Returns an empty string on success, else a message naming the parameter or array.
std::string ReadPointCloud(vtkISPH2PointCloudAlgorithm* self, vtkPolyData* input,
  PointCloud& cloud);

/// The (x, y) of every point; a message naming the first point with a non-finite coordinate.
std::string ReadPositions(vtkPolyData* input, std::vector<isph2::Vec2>& out);

/// Copies a one-component array to doubles; a message if it is not usable.
std::string ReadScalarArray(vtkDataArray* array, vtkIdType count, std::vector<double>& out);

/// Adds a 3-component double array (x, y, 0) made from 2D vectors.
void AddVectorArray(vtkFieldData* fd, const char* name, const std::vector<isph2::Vec2>& values);
/// Adds a 3-component double array from (xx, yy, xy) triples, with component names.
void AddHessianArray(vtkFieldData* fd, const char* name,
  const std::vector<Eigen::Vector3d>& values);
/// Adds a one-component double array.
void AddScalarArray(vtkFieldData* fd, const char* name, const std::vector<double>& values);

/// Adds (or replaces) a one-value integer array in field data, for counts.
void SetFieldCount(vtkFieldData* fd, const char* name, std::size_t value);

} // namespace isph2vtk

#endif
