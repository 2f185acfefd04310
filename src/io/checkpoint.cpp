// Checkpoint files (io/checkpoint.hpp): the particles through H5PartWriter/H5PartReader, the
// rest as root attributes and a dataset, then the atomic replace.
#include "io/checkpoint.hpp"

#include "io/h5_util.hpp"
#include "io/h5part_reader.hpp"
#include "io/h5part_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace isph2 {
namespace {

namespace fs = std::filesystem;

constexpr const char* kVersionAttribute = "isph2_checkpoint_version";
constexpr const char* kReferenceDensity = "reference_density";
constexpr const char* kCaseToml = "case_toml";
constexpr const char* kComplete = "complete";

[[noreturn]] void systemFail(const std::string& what, const std::string& path) {
  throw std::runtime_error("checkpoint: " + what + " '" + path + "': " + std::strerror(errno));
}

/// fsync of a file or directory: the data (or the rename) reaches the disk before we go on.
void syncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0)
    systemFail("cannot open for fsync", path);
  const int status = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  if (status != 0)
    systemFail("fsync failed for", path);
}

/// The root attributes and the case text, added to the file H5PartWriter wrote and closed.
void writeRunData(const std::string& path, const Checkpoint& c) {
  h5::QuietErrors quiet;
  const h5::Where where{path, "/"};
  h5::Handle file =
      h5::check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, where, "H5Fopen");
  const std::int32_t version = kCheckpointVersion, complete = 1;
  h5::writeAttribute(file.get(), kVersionAttribute, H5T_STD_I32LE, H5T_NATIVE_INT32, &version,
                     where);
  h5::writeAttribute(file.get(), kReferenceDensity, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                     &c.reference_density, where);
  h5::writeDataset(file.get(), kCaseToml, H5T_STD_U8LE, H5T_NATIVE_UINT8, c.case_toml.data(),
                   c.case_toml.size(), 0, where);
  h5::writeAttribute(file.get(), kComplete, H5T_STD_I32LE, H5T_NATIVE_INT32, &complete, where);
  if (file.reset() < 0)
    h5::fail(where, "H5Fclose");
}

} // namespace

void writeCheckpoint(const std::string& path, const Checkpoint& c) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  fs::remove(tmp, ec); // a leftover of a write that was killed
  {
    H5PartWriter writer(tmp, H5PartOpenMode::Truncate);
    writer.writeStep(c.state);
    writer.close();
  }
  writeRunData(tmp, c);
  syncPath(tmp, O_RDONLY);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    systemFail("cannot rename '" + tmp + "' to", path);
  const fs::path dir = fs::path(path).parent_path();
  syncPath(dir.empty() ? std::string(".") : dir.string(), O_RDONLY | O_DIRECTORY);
}

Checkpoint readCheckpoint(const std::string& path) {
  if (!fs::is_regular_file(path))
    throw std::runtime_error("checkpoint: '" + path + "' is not a file");
  Checkpoint c;
  {
    h5::QuietErrors quiet;
    const h5::Where where{path, "/"};
    h5::Handle file =
        h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, where, "H5Fopen");
    std::int32_t version = 0, complete = 0;
    if (H5Aexists(file.get(), kVersionAttribute) <= 0)
      h5::fail(where, "H5Aexists", "not an isph2 checkpoint (no isph2_checkpoint_version)");
    h5::readAttribute(file.get(), kVersionAttribute, H5T_NATIVE_INT32, &version, where);
    if (version != kCheckpointVersion)
      h5::fail(where, "H5Aread",
               "checkpoint version " + std::to_string(version) + ", this isph2 reads " +
                   std::to_string(kCheckpointVersion));
    if (H5Aexists(file.get(), kComplete) <= 0)
      h5::fail(where, "H5Aexists", "incomplete checkpoint (no 'complete' attribute)");
    h5::readAttribute(file.get(), kComplete, H5T_NATIVE_INT32, &complete, where);
    h5::readAttribute(file.get(), kReferenceDensity, H5T_NATIVE_DOUBLE, &c.reference_density,
                      where);
    const std::size_t n = h5::datasetLength(file.get(), kCaseToml, where);
    std::vector<std::uint8_t> text(n);
    h5::readDataset(file.get(), kCaseToml, H5T_NATIVE_UINT8, text.data(), n, where);
    c.case_toml.assign(text.begin(), text.end());
  }
  const H5PartReader reader(path);
  if (reader.stepCount() != 1)
    throw std::runtime_error("checkpoint: '" + path + "' holds " +
                             std::to_string(reader.stepCount()) + " steps, expected 1");
  c.state = reader.readStep(0);
  c.state.checkConsistent();
  return c;
}

} // namespace isph2
