#include "io/h5part_writer.hpp"

#include "io/h5_util.hpp"
#include "io/h5part_layout.hpp"
#include "particles/fields.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace isph2 {

struct H5PartWriter::Impl {
  std::string path;
  h5::Handle file;
  H5PartWriterOptions options;
  std::size_t next_step = 0;
  std::vector<double> buffer; // reused between steps: one component at a time
};

namespace {

// What writing one step needs: the open step group and where to put one component.
struct StepSink {
  hid_t group;
  const h5::Where& where;
  int gzip_level;
  std::vector<double>& buffer;
};

void writeDoubles(const StepSink& sink, const char* name, const double* data, std::size_t n) {
  h5::writeDataset(sink.group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, n, sink.gzip_level,
                   sink.where);
}

void writeDoubles(const StepSink& sink, const char* name, const std::vector<double>& values) {
  writeDoubles(sink, name, values.data(), values.size());
}

// Writes the components of a 2-vector field as datasets named[0], named[1], and a zero third
// component named[2], so that ParaView builds a 3-vector (VTK's vectors are 3-D).
void writeVec2(const StepSink& sink, const std::vector<Vec2>& values,
               const std::string (&named)[3]) {
  const std::size_t n = values.size();
  sink.buffer.resize(n);
  for (int c = 0; c < 2; ++c) {
    for (std::size_t i = 0; i < n; ++i) sink.buffer[i] = values[i][c];
    writeDoubles(sink, named[c].c_str(), sink.buffer);
  }
  sink.buffer.assign(n, 0.0);
  writeDoubles(sink, named[2].c_str(), sink.buffer);
}

void writeVectorField(const StepSink& sink, const char* field, const std::vector<Vec2>& values) {
  const std::string named[3] = {h5part::componentName(field, 0), h5part::componentName(field, 1),
                                h5part::componentName(field, 2)};
  writeVec2(sink, values, named);
}

void writeParticleData(const StepSink& sink, const ParticleSet& ps) {
  const std::string coords[3] = {h5part::x, h5part::y, h5part::z};
  writeVec2(sink, ps.position, coords);
  writeVectorField(sink, field::velocity, ps.velocity);
  writeVectorField(sink, field::surface_normal, ps.surface_normal);
  writeDoubles(sink, field::pressure, ps.pressure);
  writeDoubles(sink, field::density, ps.density);
  writeDoubles(sink, field::volume, ps.volume);
  writeDoubles(sink, field::mass, ps.mass);
  writeDoubles(sink, field::det_L, ps.det_L);
  writeDoubles(sink, field::lambda_min, ps.lambda_min);

  // kind is an enum in memory; in the file a plain int32, so h5py and ParaView see ordinary
  // integers whatever the enum's underlying type becomes.
  std::vector<std::int32_t> kinds(ps.kind.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) kinds[i] = static_cast<std::int32_t>(ps.kind[i]);
  h5::writeDataset(sink.group, field::kind, H5T_STD_I32LE, H5T_NATIVE_INT32, kinds.data(),
                   kinds.size(), sink.gzip_level, sink.where);
  h5::writeDataset(sink.group, field::free_surface, H5T_STD_U8LE, H5T_NATIVE_UINT8,
                   ps.free_surface.data(), ps.free_surface.size(), sink.gzip_level, sink.where);
}

// Written after the datasets: a step group with TimeValue is complete (see dropIncompleteStep).
void writeStepAttributes(hid_t group, const ParticleSet& ps, const h5::Where& where) {
  const std::int64_t step = ps.step;
  h5::writeAttribute(group, field::step, H5T_STD_I64LE, H5T_NATIVE_INT64, &step, where);
  h5::writeAttribute(group, field::dt, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &ps.dt, where);
  h5::writeAttribute(group, field::time, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &ps.time, where);
  h5::writeAttribute(group, h5part::time_value, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &ps.time,
                     where);
}

// After a crash the last group may lack its TimeValue (written last): drop it before appending,
// so the file again holds only complete steps.
std::size_t dropIncompleteStep(hid_t file, std::size_t count, const h5::Where& where) {
  if (count == 0) return 0;
  const std::string last = h5part::stepGroupName(count - 1);
  const htri_t complete =
      H5Aexists_by_name(file, last.c_str(), h5part::time_value, H5P_DEFAULT);
  h5::check(complete, where, "H5Aexists_by_name");
  if (complete > 0) return count;
  h5::check(H5Ldelete(file, last.c_str(), H5P_DEFAULT), where, "H5Ldelete");
  return count - 1;
}

h5::Handle fileAccessList(const H5PartWriterOptions& options, const h5::Where& where) {
  h5::Handle fapl = h5::check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, where, "H5Pcreate");
  if (!options.lock_file)
    h5::check(H5Pset_file_locking(fapl.get(), false, true), where, "H5Pset_file_locking");
  return fapl;
}

h5::Handle createFile(const std::string& path, hid_t fapl, const h5::Where& where) {
  h5::Handle file = h5::check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl),
                              H5Fclose, where, "H5Fcreate");
  const std::int32_t version = h5part::version;
  h5::writeAttribute(file.get(), h5part::version_attribute, H5T_STD_I32LE, H5T_NATIVE_INT32,
                     &version, where);
  return file;
}

} // namespace

H5PartWriter::H5PartWriter() : impl_(std::make_unique<Impl>()) {}

H5PartWriter::H5PartWriter(const std::string& path, H5PartOpenMode mode,
                           H5PartWriterOptions options)
    : H5PartWriter() {
  open(path, mode, options);
}

H5PartWriter::~H5PartWriter() {
  if (impl_) {
    h5::QuietErrors quiet;
    impl_->file.reset(); // a destructor must not throw; close() reports failures
  }
}

H5PartWriter::H5PartWriter(H5PartWriter&&) noexcept = default;
H5PartWriter& H5PartWriter::operator=(H5PartWriter&&) noexcept = default;

void H5PartWriter::open(const std::string& path, H5PartOpenMode mode,
                        H5PartWriterOptions options) {
  if (!impl_) impl_ = std::make_unique<Impl>();
  close();
  if (options.gzip_level < 0 || options.gzip_level > 9)
    throw std::invalid_argument("H5PartWriter: gzip_level " + std::to_string(options.gzip_level) +
                                " for '" + path + "' is outside 0..9");
  h5::QuietErrors quiet;
  const h5::Where where{path, {}};
  const h5::Handle fapl = fileAccessList(options, where);
  h5::Handle file;
  std::size_t next_step = 0;
  if (mode == H5PartOpenMode::Append && std::filesystem::exists(path)) {
    file = h5::check(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose, where,
                     "H5Fopen");
    next_step = dropIncompleteStep(file.get(), h5::countStepGroups(file.get(), where), where);
  } else {
    file = createFile(path, fapl.get(), where);
  }
  impl_->path = path;
  impl_->file = std::move(file);
  impl_->options = options;
  impl_->next_step = next_step;
}

void H5PartWriter::writeStep(const ParticleSet& particles) {
  if (!isOpen())
    throw std::runtime_error("H5PartWriter::writeStep: no file is open (last file: '" + path() +
                             "')");
  particles.checkConsistent();
  h5::QuietErrors quiet;
  const std::string name = h5part::stepGroupName(impl_->next_step);
  const h5::Where where{impl_->path, "/" + name};
  const hid_t file = impl_->file.get();
  try {
    h5::Handle group =
        h5::check(H5Gcreate2(file, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  H5Gclose, where, "H5Gcreate2");
    writeParticleData(StepSink{group.get(), where, impl_->options.gzip_level, impl_->buffer},
                      particles);
    writeStepAttributes(group.get(), particles, where);
  } catch (...) {
    // Leave no half-written step behind, so the next writeStep can reuse the index.
    if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(file, name.c_str(), H5P_DEFAULT);
    throw;
  }
  h5::check(H5Fflush(file, H5F_SCOPE_LOCAL), where, "H5Fflush");
  ++impl_->next_step;
}

void H5PartWriter::close() {
  if (!isOpen()) return;
  h5::QuietErrors quiet;
  if (impl_->file.reset() < 0) h5::fail(h5::Where{impl_->path, {}}, "H5Fclose");
}

bool H5PartWriter::isOpen() const { return impl_ && impl_->file.valid(); }

const std::string& H5PartWriter::path() const {
  static const std::string none;
  return impl_ ? impl_->path : none;
}

std::size_t H5PartWriter::stepsWritten() const { return impl_ ? impl_->next_step : 0; }

} // namespace isph2
