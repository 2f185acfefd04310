// Private to ISPH2::Filters (not wrapped, not installed): a solver state (isph2::ParticleSet)
// to and from the data contract's vtkPolyData (docs/architecture.md section 3), and the extra
// field data the state algorithms put next to it so that downstream filters need no case
// file: the effective case TOML, spacing, smoothing length, density and gravity.
#ifndef vtkISPH2StateConversion_h
#define vtkISPH2StateConversion_h

#include "cases/case_definition.hpp"
#include "particles/particle_set.hpp"

#include <cstddef>
#include <string>

class vtkPolyData;

namespace isph2vtk
{

/// Names of the field data added next to the contract's time/step/dt.
namespace extra
{
inline constexpr const char* case_toml = "case_toml";       ///< vtkStringArray, 1 value
inline constexpr const char* case_name = "case_name";       ///< vtkStringArray, 1 value
inline constexpr const char* particle_spacing = "particle_spacing"; ///< dx [m]
inline constexpr const char* smoothing_length = "smoothing_length"; ///< h [m]
inline constexpr const char* reference_density = "reference_density"; ///< rho0 [kg/m^3]
inline constexpr const char* gravity = "gravity"; ///< 3 components [m/s^2]; absent: none
} // namespace extra

/// Fills `output` (cleared first) with the state: vertices, the contract's point arrays
/// (vectors with z = 0, kind as int32, free_surface as uint8) and field data time/step/dt.
void WriteState(const isph2::ParticleSet& state, vtkPolyData* output);

/// Adds the case's field data (extra::*). `toml` is the effective case document.
void WriteCaseFieldData(const isph2::CaseDefinition& def, const std::string& toml,
  vtkPolyData* output);

/// Reads a state from a vtkPolyData that follows the contract. Required: points and the
/// point arrays velocity, pressure, density, volume, mass and kind; free_surface, det_L,
/// lambda_min and surface_normal are optional (zero when absent), and so are the field
/// data time (else the data's DATA_TIME_STEP, else 0), step and dt. Returns "" on success, else a message naming the array.
std::string ReadState(vtkPolyData* input, isph2::ParticleSet& state);

/// The effective case TOML stored by WriteCaseFieldData, or "" when there is none.
std::string ReadCaseToml(vtkPolyData* input);

/// A case file path: `name` itself when it names a file or is not a bare scene name (it has
/// a '/' or an extension; the core's loader then says what is wrong with it: missing, a
/// directory, ...); for a bare scene name such as "hydrostatic", the file cases/<name>.toml
/// of the source tree; "" when that does not exist.
std::string ResolveCasePath(const std::string& name);

/// Bytes held by a state's arrays (capacities), for the cache's memory report.
std::size_t StateBytes(const isph2::ParticleSet& state);

} // namespace isph2vtk

#endif
