#include "io/h5part_reader.hpp"

#include "io/h5_util.hpp"
#include "io/h5part_layout.hpp"
#include "particles/fields.hpp"

#include <stdexcept>
#include <vector>

namespace isph2 {

struct H5PartReader::Impl {
  std::string path;
  h5::Handle file;
};

namespace {

// What reading one step needs: the open step group and the particle count.
struct StepSource {
  hid_t group;
  const h5::Where& where;
  std::size_t n;
};

void readDoubles(const StepSource& src, const char* name, std::vector<double>& out) {
  out.resize(src.n);
  h5::readDataset(src.group, name, H5T_NATIVE_DOUBLE, out.data(), src.n, src.where);
}

// Reads two component datasets into a 2-vector field; the file's third (zero) is ignored.
void readVec2(const StepSource& src, const std::string& name0, const std::string& name1,
              std::vector<Vec2>& out) {
  std::vector<double> buffer;
  out.resize(src.n);
  const std::string* names[2] = {&name0, &name1};
  for (int c = 0; c < 2; ++c) {
    readDoubles(src, names[c]->c_str(), buffer);
    for (std::size_t i = 0; i < src.n; ++i) out[i][c] = buffer[i];
  }
}

void readVectorField(const StepSource& src, const char* field, std::vector<Vec2>& out) {
  readVec2(src, h5part::componentName(field, 0), h5part::componentName(field, 1), out);
}

[[noreturn]] void badValue(const StepSource& src, const char* name, std::size_t i, long value,
                           const char* allowed) {
  throw std::runtime_error("H5PartReader: '" + src.where.file + "' " + src.where.object + "/" +
                           name + "[" + std::to_string(i) + "] = " + std::to_string(value) +
                           ", expected " + allowed);
}

void readIntegerFields(const StepSource& src, ParticleSet& ps) {
  std::vector<std::int32_t> kinds(src.n);
  h5::readDataset(src.group, field::kind, H5T_NATIVE_INT32, kinds.data(), src.n, src.where);
  for (std::size_t i = 0; i < src.n; ++i) {
    if (kinds[i] < 0 || kinds[i] > static_cast<std::int32_t>(Kind::Piston))
      badValue(src, field::kind, i, kinds[i], "0..3 (fluid, wall, dummy, piston)");
    ps.kind[i] = static_cast<Kind>(kinds[i]);
  }
  h5::readDataset(src.group, field::free_surface, H5T_NATIVE_UINT8, ps.free_surface.data(),
                  src.n, src.where);
  for (std::size_t i = 0; i < src.n; ++i)
    if (ps.free_surface[i] > 1) badValue(src, field::free_surface, i, ps.free_surface[i], "0 or 1");
}

void readStepAttributes(hid_t group, const h5::Where& where, ParticleSet& ps) {
  std::int64_t step = 0;
  h5::readAttribute(group, h5part::time_value, H5T_NATIVE_DOUBLE, &ps.time, where);
  h5::readAttribute(group, field::step, H5T_NATIVE_INT64, &step, where);
  h5::readAttribute(group, field::dt, H5T_NATIVE_DOUBLE, &ps.dt, where);
  ps.step = step;
}

} // namespace

H5PartReader::H5PartReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  h5::QuietErrors quiet;
  const h5::Where where{path, {}};
  impl_->path = path;
  impl_->file =
      h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, where, "H5Fopen");
}

H5PartReader::~H5PartReader() {
  if (impl_) {
    h5::QuietErrors quiet;
    impl_->file.reset();
  }
}

H5PartReader::H5PartReader(H5PartReader&&) noexcept = default;
H5PartReader& H5PartReader::operator=(H5PartReader&&) noexcept = default;

std::size_t H5PartReader::stepCount() const {
  h5::QuietErrors quiet;
  return h5::countStepGroups(impl_->file.get(), h5::Where{impl_->path, {}});
}

ParticleSet H5PartReader::readStep(std::size_t index) const {
  h5::QuietErrors quiet;
  const std::string name = h5part::stepGroupName(index);
  const h5::Where where{impl_->path, "/" + name};
  const hid_t file = impl_->file.get();
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0)
    throw std::runtime_error("H5PartReader: '" + impl_->path + "' has no step " +
                             std::to_string(index) + " (it has " +
                             std::to_string(stepCount()) + " steps)");
  h5::Handle group = h5::check(H5Gopen2(file, name.c_str(), H5P_DEFAULT), H5Gclose, where,
                               "H5Gopen2");
  const StepSource src{group.get(), where, h5::datasetLength(group.get(), h5part::x, where)};

  ParticleSet ps;
  ps.resize(src.n);
  readVec2(src, h5part::x, h5part::y, ps.position);
  readVectorField(src, field::velocity, ps.velocity);
  readVectorField(src, field::surface_normal, ps.surface_normal);
  readDoubles(src, field::pressure, ps.pressure);
  readDoubles(src, field::density, ps.density);
  readDoubles(src, field::volume, ps.volume);
  readDoubles(src, field::mass, ps.mass);
  readDoubles(src, field::det_L, ps.det_L);
  readDoubles(src, field::lambda_min, ps.lambda_min);
  readIntegerFields(src, ps);
  readStepAttributes(group.get(), where, ps);
  return ps;
}

ParticleSet H5PartReader::readLastStep() const {
  const std::size_t count = stepCount();
  if (count == 0) throw std::runtime_error("H5PartReader: '" + impl_->path + "' has no steps");
  return readStep(count - 1);
}

const std::string& H5PartReader::path() const { return impl_->path; }

std::size_t h5partStepCount(const std::string& path) { return H5PartReader(path).stepCount(); }

ParticleSet readH5PartStep(const std::string& path, std::size_t index) {
  return H5PartReader(path).readStep(index);
}

} // namespace isph2
