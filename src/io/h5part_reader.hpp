// H5PartReader: reads back files written by H5PartWriter (layout in io/h5part_layout.hpp),
// e.g. to restart a run. Every field of the data contract round-trips bit for bit.
#pragma once

#include "particles/particle_set.hpp"

#include <cstddef>
#include <memory>
#include <string>

namespace isph2 {

class H5PartReader {
public:
  /// Opens path read-only. Throws std::runtime_error naming the file and the HDF5 call.
  explicit H5PartReader(const std::string& path);
  ~H5PartReader();
  H5PartReader(H5PartReader&&) noexcept;
  H5PartReader& operator=(H5PartReader&&) noexcept;
  H5PartReader(const H5PartReader&) = delete;
  H5PartReader& operator=(const H5PartReader&) = delete;

  /// Number of "Step#N" groups in the file.
  std::size_t stepCount() const;
  /// Reads group "Step#<index>". Throws std::runtime_error naming the file, the step and the
  /// dataset or attribute when one is missing, has the wrong length, or a kind or
  /// free_surface value is out of range.
  ParticleSet readStep(std::size_t index) const;
  /// readStep(stepCount() - 1); throws if the file has no step.
  ParticleSet readLastStep() const;
  const std::string& path() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// H5PartReader(path).stepCount().
std::size_t h5partStepCount(const std::string& path);
/// H5PartReader(path).readStep(index).
ParticleSet readH5PartStep(const std::string& path, std::size_t index);

} // namespace isph2
