// Small RAII and error helpers over the HDF5 C API, private to the io library: include it
// only from io/*.cpp (and the io tests), so that no public header pulls in <hdf5.h>.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <string>
#include <utility>

namespace isph2::h5 {

/// Owns one HDF5 identifier and closes it with the matching H5?close function.
class Handle {
public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      close_ = other.close_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes now; returns the close call's status (negative on failure, e.g. a failed flush).
  herr_t reset() {
    herr_t status = 0;
    if (id_ >= 0 && close_ != nullptr) status = close_(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }

private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

/// Turns HDF5's automatic error printing off for its lifetime (we throw our own message,
/// which includes HDF5's innermost error text) and restores the caller's setting afterwards,
/// so a host such as pvpython keeps its own error handling.
class QuietErrors {
public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// Where an HDF5 call happened, for error messages: the file and an object inside it.
struct Where {
  const std::string& file;
  std::string object; // e.g. "/Step#3/pressure"; may be empty
};

/// Throws std::runtime_error "<call> failed for '<file>' [object]: <detail> (HDF5: <text>)".
/// Reads HDF5's current error stack, so call it right after the failing call.
[[noreturn]] void fail(const Where& where, const char* call, const std::string& detail = {});

/// Returns Handle(id, close), or fail()s when id is negative.
Handle check(hid_t id, Handle::Closer close, const Where& where, const char* call);
/// fail()s when status is negative.
void check(herr_t status, const Where& where, const char* call);

/// Writes a 1-D dataset of n values. gzip_level 0 = contiguous, 1..9 = chunked + deflate.
void writeDataset(hid_t parent, const char* name, hid_t file_type, hid_t mem_type,
                  const void* data, std::size_t n, int gzip_level, const Where& where);
/// Length of a 1-D dataset; fail()s when it is missing or not 1-D.
std::size_t datasetLength(hid_t parent, const char* name, const Where& where);
/// Reads a 1-D dataset of exactly n values, converting to mem_type.
void readDataset(hid_t parent, const char* name, hid_t mem_type, void* data, std::size_t n,
                 const Where& where);

/// Writes (or overwrites) a scalar attribute on obj.
void writeAttribute(hid_t obj, const char* name, hid_t file_type, hid_t mem_type,
                    const void* value, const Where& where);
/// Reads a scalar attribute of obj, converting to mem_type; fail()s when it is missing.
void readAttribute(hid_t obj, const char* name, hid_t mem_type, void* value,
                   const Where& where);

/// Number of "Step#<digits>" groups at the root of file (the H5Part steps). fail()s unless
/// they are numbered 0..N-1, since both ParaView and our reader address steps by index.
std::size_t countStepGroups(hid_t file, const Where& where);

} // namespace isph2::h5
