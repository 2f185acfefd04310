// The H5Part layout of isph2 files (ARCHITECTURE.md section 5), shared by writer and reader.
//
// One group per step, "Step#0", "Step#1", ... , each holding 1-D datasets of one value per
// particle:
//   x, y, z                  double; z = 0 (ParaView's H5PartReader takes points from x,y,z)
//   velocity_0/_1/_2         double; _2 = 0
//   surface_normal_0/_1/_2   double; _2 = 0
//   pressure, density, volume, mass, det_L, lambda_min   double
//   kind                     int32 (isph2::Kind)
//   free_surface             uint8 (0/1)
// Vectors are stored as components "<name>_<i>" because ParaView 5.11's H5PartReader (with
// CombineVectorComponents on, its default) joins datasets matching "(.*)_([0-9]+)" into one
// array named after the prefix; a third, zero component makes them 3-vectors as VTK expects.
// Step attributes: TimeValue (double; the name ParaView's reader takes time steps from),
// time (the same value under the data-contract name), step (int64), dt (double).
// File attribute: isph2_h5part_version (int32).
#pragma once

#include <cstddef>
#include <string>

namespace isph2::h5part {

inline constexpr const char* x = "x";
inline constexpr const char* y = "y";
inline constexpr const char* z = "z";
/// Step attribute that ParaView's H5PartReader reads as the time of a step (a double).
inline constexpr const char* time_value = "TimeValue";
inline constexpr const char* version_attribute = "isph2_h5part_version";
inline constexpr int version = 1;

/// "Step#<index>", the group of one step.
inline std::string stepGroupName(std::size_t index) { return "Step#" + std::to_string(index); }

/// "<field>_<component>", the dataset of one vector component.
inline std::string componentName(const char* field, int component) {
  return std::string(field) + "_" + std::to_string(component);
}

} // namespace isph2::h5part
