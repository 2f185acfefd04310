// H5PartWriter: a particle time series in one HDF5 file, readable by ParaView's H5PartReader
// as points with time steps, by h5py, and by isph2::H5PartReader for restarts.
// The layout is described in io/h5part_layout.hpp.
#pragma once

#include "particles/particle_set.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace isph2 {

struct H5PartWriterOptions {
  /// 0 = no compression (contiguous datasets); 1..9 = chunked datasets with shuffle + deflate.
  int gzip_level = 0;
  /// HDF5 locks a file open for writing, so no other process (ParaView, h5py) can open it
  /// until close(). false skips the lock so a running simulation can be watched: each step
  /// is flushed, but a reader that opens the file in the middle of a write may still fail
  /// and must retry; and nothing then stops two writers from corrupting one file.
  bool lock_file = true;
};

enum class H5PartOpenMode {
  Truncate, ///< create the file, discarding any previous content
  Append    ///< continue after the last step of an existing file (created if missing)
};

class H5PartWriter {
public:
  H5PartWriter();
  /// Same as open(path, mode).
  explicit H5PartWriter(const std::string& path, H5PartOpenMode mode = H5PartOpenMode::Truncate,
                        H5PartWriterOptions options = {});
  ~H5PartWriter(); // closes; errors on close are swallowed here, call close() to see them
  H5PartWriter(H5PartWriter&&) noexcept;
  H5PartWriter& operator=(H5PartWriter&&) noexcept;
  H5PartWriter(const H5PartWriter&) = delete;
  H5PartWriter& operator=(const H5PartWriter&) = delete;

  /// Opens path for writing (closing any file already open).
  /// Throws std::runtime_error naming the file and the HDF5 call that failed.
  void open(const std::string& path, H5PartOpenMode mode = H5PartOpenMode::Truncate,
            H5PartWriterOptions options = {});
  /// Appends group "Step#<stepsWritten()>" with every field of the data contract and the
  /// time/step/dt attributes, then flushes the file so a crash loses at most this step.
  /// Throws std::logic_error if particles' arrays disagree in size, std::runtime_error
  /// (naming file, object and HDF5 call) on HDF5 failure or when no file is open.
  void writeStep(const ParticleSet& particles);
  /// Closes the file. Throws std::runtime_error if HDF5 fails to close (e.g. disk full).
  void close();

  bool isOpen() const;
  const std::string& path() const;
  /// Index of the next step group; after open(Append) it is the existing step count.
  std::size_t stepsWritten() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace isph2
