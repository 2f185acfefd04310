// H5PartWriter / H5PartReader: bit-identical round trip, layout seen through the raw HDF5 API
// (what ParaView and h5py rely on), append/restart, and errors that name the file.
#include "io/h5_util.hpp"
#include "io/h5part_layout.hpp"
#include "io/h5part_reader.hpp"
#include "io/h5part_writer.hpp"
#include "particles/fields.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

using namespace isph2;
using isph2::test::tempPath;
namespace fs = std::filesystem;

namespace {

// Awkward doubles on purpose: a text or float round trip would change them, a binary one not.
ParticleSet makeSet(std::size_t n, int s) {
  ParticleSet ps;
  ps.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) + 0.1 * s;
    ps.position[i] = Vec2(std::sin(t) / 3.0, std::exp(-t) * 1e-7);
    ps.velocity[i] = Vec2(-0.0, 1.0 / (t + 3.0));
    ps.pressure[i] = i == 0 ? std::numeric_limits<double>::denorm_min() : 1e5 * std::cos(t);
    ps.density[i] = 1000.0 + std::nextafter(t, 1e9);
    ps.volume[i] = 1e-4 / 7.0;
    ps.mass[i] = ps.density[i] * ps.volume[i];
    ps.kind[i] = static_cast<Kind>((i + static_cast<std::size_t>(s)) % 4);
    ps.free_surface[i] = static_cast<std::uint8_t>(i % 3 == 0);
    ps.det_L[i] = i == 1 ? std::numeric_limits<double>::quiet_NaN() : 0.3 * t;
    ps.lambda_min[i] = i == 2 ? -std::numeric_limits<double>::infinity() : t / 11.0;
    ps.surface_normal[i] = Vec2(std::cos(t), std::sin(t));
  }
  ps.time = 0.1 * s + 1.0 / 3.0;
  ps.step = 1000000007LL * s;
  ps.dt = 1.0 / 3000.0;
  return ps;
}

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

bool same(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i].x(), b[i].x()) || !same(a[i].y(), b[i].y())) return false;
  return true;
}

void requireIdentical(const ParticleSet& got, const ParticleSet& want) {
  REQUIRE(got.size() == want.size());
  CHECK(same(got.position, want.position));
  CHECK(same(got.velocity, want.velocity));
  CHECK(same(got.pressure, want.pressure));
  CHECK(same(got.density, want.density));
  CHECK(same(got.volume, want.volume));
  CHECK(same(got.mass, want.mass));
  CHECK(got.kind == want.kind);
  CHECK(got.free_surface == want.free_surface);
  CHECK(same(got.det_L, want.det_L));
  CHECK(same(got.lambda_min, want.lambda_min));
  CHECK(same(got.surface_normal, want.surface_normal));
  CHECK(same(got.time, want.time));
  CHECK(got.step == want.step);
  CHECK(same(got.dt, want.dt));
}

void writeSteps(const std::string& path, int steps, std::size_t n, H5PartWriterOptions opt = {}) {
  H5PartWriter writer(path, H5PartOpenMode::Truncate, opt);
  for (int s = 0; s < steps; ++s) writer.writeStep(makeSet(n, s));
  CHECK(writer.stepsWritten() == static_cast<std::size_t>(steps));
  writer.close();
  CHECK_FALSE(writer.isOpen());
}

// Raw HDF5 access, as ParaView's reader and h5py see the file.
struct RawFile {
  h5::Handle file;
  explicit RawFile(const std::string& path)
      : file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose) {
    REQUIRE(file.valid());
  }
  h5::Handle group(const std::string& name) const {
    h5::Handle g(H5Gopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Gclose);
    REQUIRE(g.valid());
    return g;
  }
};

H5T_class_t datasetClass(hid_t group, const char* name, std::size_t* size) {
  h5::Handle dset(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  REQUIRE(dset.valid());
  h5::Handle type(H5Dget_type(dset.get()), H5Tclose);
  *size = H5Tget_size(type.get());
  return H5Tget_class(type.get());
}

} // namespace

TEST_CASE("H5Part: every field round-trips bit-identically over several steps", "[h5part]") {
  const std::string path = tempPath("roundtrip.h5part");
  writeSteps(path, 4, 37);
  H5PartReader reader(path);
  REQUIRE(reader.stepCount() == 4);
  CHECK(h5partStepCount(path) == 4);
  for (int s = 0; s < 4; ++s) {
    INFO("step " << s);
    requireIdentical(reader.readStep(static_cast<std::size_t>(s)), makeSet(37, s));
  }
  requireIdentical(reader.readLastStep(), makeSet(37, 3));
  requireIdentical(readH5PartStep(path, 2), makeSet(37, 2));
}

TEST_CASE("H5Part: gzip option and empty particle sets round-trip", "[h5part]") {
  const std::string path = tempPath("gzip.h5part");
  writeSteps(path, 2, 5000, H5PartWriterOptions{6});
  requireIdentical(readH5PartStep(path, 1), makeSet(5000, 1));

  const std::string empty = tempPath("empty.h5part");
  writeSteps(empty, 1, 0, H5PartWriterOptions{4});
  const ParticleSet got = readH5PartStep(empty, 0);
  CHECK(got.size() == 0);
  CHECK(same(got.time, makeSet(0, 0).time));
}

TEST_CASE("H5Part: layout is what ParaView's H5PartReader expects", "[h5part]") {
  const std::string path = tempPath("layout.h5part");
  writeSteps(path, 3, 4);
  RawFile raw(path);
  for (int s = 0; s < 3; ++s) {
    h5::Handle g = raw.group("Step#" + std::to_string(s));
    std::size_t size = 0;
    for (const char* name : {"x", "y", "z", "velocity_0", "velocity_1", "velocity_2",
                             "surface_normal_0", "surface_normal_1", "surface_normal_2",
                             "pressure", "density", "volume", "mass", "det_L", "lambda_min"}) {
      INFO(name);
      CHECK(datasetClass(g.get(), name, &size) == H5T_FLOAT);
      CHECK(size == 8);
    }
    CHECK(datasetClass(g.get(), field::kind, &size) == H5T_INTEGER);
    CHECK(size == 4);
    CHECK(datasetClass(g.get(), field::free_surface, &size) == H5T_INTEGER);
    CHECK(size == 1);

    double time_value = -1, time = -1, dt = -1;
    std::int64_t step = -1;
    const h5::Where where{path, {}};
    h5::readAttribute(g.get(), "TimeValue", H5T_NATIVE_DOUBLE, &time_value, where);
    h5::readAttribute(g.get(), "time", H5T_NATIVE_DOUBLE, &time, where);
    h5::readAttribute(g.get(), "step", H5T_NATIVE_INT64, &step, where);
    h5::readAttribute(g.get(), "dt", H5T_NATIVE_DOUBLE, &dt, where);
    const ParticleSet want = makeSet(4, s);
    CHECK(same(time_value, want.time));
    CHECK(same(time, want.time));
    CHECK(step == want.step);
    CHECK(same(dt, want.dt));

    // z and the third vector components are zeros, so ParaView sees planar 3-vectors.
    double z[4] = {1, 1, 1, 1}, v2[4] = {1, 1, 1, 1};
    h5::readDataset(g.get(), "z", H5T_NATIVE_DOUBLE, z, 4, where);
    h5::readDataset(g.get(), "velocity_2", H5T_NATIVE_DOUBLE, v2, 4, where);
    for (int i = 0; i < 4; ++i) CHECK((z[i] == 0.0 && v2[i] == 0.0));
  }
  std::int32_t version = 0;
  h5::readAttribute(raw.file.get(), h5part::version_attribute, H5T_NATIVE_INT32, &version,
                    h5::Where{path, {}});
  CHECK(version == h5part::version);
}

TEST_CASE("H5Part: append continues the step numbering, truncate starts over", "[h5part]") {
  const std::string path = tempPath("append.h5part");
  writeSteps(path, 2, 10);
  {
    H5PartWriter writer(path, H5PartOpenMode::Append);
    CHECK(writer.stepsWritten() == 2);
    writer.writeStep(makeSet(12, 7)); // the particle count may change between steps
  } // RAII close
  REQUIRE(h5partStepCount(path) == 3);
  requireIdentical(readH5PartStep(path, 0), makeSet(10, 0));
  requireIdentical(readH5PartStep(path, 2), makeSet(12, 7));

  writeSteps(path, 1, 3);
  CHECK(h5partStepCount(path) == 1);

  const std::string fresh = tempPath("append_new.h5part");
  fs::remove(fresh);
  H5PartWriter writer(fresh, H5PartOpenMode::Append);
  CHECK(writer.stepsWritten() == 0);
}

TEST_CASE("H5Part: a flushed step is readable while the writer is still open", "[h5part]") {
  const std::string path = tempPath("flushed.h5part");
  H5PartWriter writer(path);
  writer.writeStep(makeSet(8, 0));
  writer.writeStep(makeSet(8, 1));
  H5PartReader reader(path);
  CHECK(reader.stepCount() == 2);
  requireIdentical(reader.readStep(1), makeSet(8, 1));
}

TEST_CASE("H5Part: writing without a file lock (live viewing) round-trips too", "[h5part]") {
  // That another process can then open the file was checked by hand with pvpython; here
  // only that the option takes effect without changing the content.
  const std::string path = tempPath("unlocked.h5part");
  H5PartWriterOptions options;
  options.lock_file = false;
  writeSteps(path, 2, 6, options);
  H5PartWriter append(path, H5PartOpenMode::Append, options);
  append.writeStep(makeSet(6, 2));
  append.close();
  for (int s = 0; s < 3; ++s)
    requireIdentical(readH5PartStep(path, static_cast<std::size_t>(s)), makeSet(6, s));
}

TEST_CASE("H5Part: errors name the file and the failing call", "[h5part][errors]") {
  const std::string bad = "/nonexistent-dir-isph2/out.h5part";
  H5PartWriter writer;
  CHECK_THROWS_WITH(writer.open(bad), Catch::Contains(bad) && Catch::Contains("H5Fcreate"));
  CHECK_FALSE(writer.isOpen());
  CHECK_THROWS_WITH(writer.writeStep(makeSet(3, 0)), Catch::Contains("no file is open"));
  CHECK_THROWS_WITH(H5PartWriter(tempPath("g.h5part"), H5PartOpenMode::Truncate,
                                 H5PartWriterOptions{10}),
                    Catch::Contains("gzip_level 10"));

  CHECK_THROWS_WITH(H5PartReader(bad), Catch::Contains(bad) && Catch::Contains("H5Fopen"));

  const std::string path = tempPath("errors.h5part");
  writeSteps(path, 2, 3);
  CHECK_THROWS_WITH(readH5PartStep(path, 5),
                    Catch::Contains(path) && Catch::Contains("no step 5") &&
                        Catch::Contains("2 steps"));

  ParticleSet broken = makeSet(4, 0);
  broken.pressure.pop_back();
  H5PartWriter ok(path);
  CHECK_THROWS_AS(ok.writeStep(broken), std::logic_error);
  ok.writeStep(makeSet(4, 0)); // the failed step left nothing behind
  CHECK(ok.stepsWritten() == 1);
}

TEST_CASE("H5Part: reader rejects a missing dataset and out-of-range values", "[h5part][errors]") {
  const std::string path = tempPath("tampered.h5part");
  writeSteps(path, 1, 3);
  {
    h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
    REQUIRE(file.valid());
    REQUIRE(H5Ldelete(file.get(), "Step#0/det_L", H5P_DEFAULT) >= 0);
    const std::int32_t kinds[3] = {0, 9, 1};
    h5::Handle g(H5Gopen2(file.get(), "Step#0", H5P_DEFAULT), H5Gclose);
    REQUIRE(H5Ldelete(g.get(), "kind", H5P_DEFAULT) >= 0);
    h5::writeDataset(g.get(), "kind", H5T_STD_I32LE, H5T_NATIVE_INT32, kinds, 3, 0,
                     h5::Where{path, {}});
  }
  CHECK_THROWS_WITH(readH5PartStep(path, 0),
                    Catch::Contains(path) && Catch::Contains("Step#0/det_L"));
  {
    h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
    const double zeros[3] = {0, 0, 0};
    h5::writeDataset(file.get(), "Step#0/det_L", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, zeros, 3, 0,
                     h5::Where{path, {}});
  }
  CHECK_THROWS_WITH(readH5PartStep(path, 0),
                    Catch::Contains("kind[1] = 9") && Catch::Contains(path));
}
