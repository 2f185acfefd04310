#include "io/h5_util.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <string_view>

namespace isph2::h5 {

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

namespace {

// Collects the innermost (most specific) and outermost descriptions of the error stack.
struct StackText {
  std::string innermost;
  std::string outermost;
};

herr_t collect(unsigned n, const H5E_error2_t* err, void* client) {
  auto* text = static_cast<StackText*>(client);
  const std::string desc = err->desc != nullptr ? err->desc : "";
  if (n == 0) text->innermost = desc;
  text->outermost = desc;
  return 0;
}

std::string hdf5StackText() {
  StackText text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect, &text);
  if (text.innermost.empty()) return {};
  if (text.outermost.empty() || text.outermost == text.innermost) return text.innermost;
  return text.outermost + ": " + text.innermost;
}

} // namespace

void fail(const Where& where, const char* call, const std::string& detail) {
  std::string msg = std::string(call) + " failed for '" + where.file + "'";
  if (!where.object.empty()) msg += " object '" + where.object + "'";
  if (!detail.empty()) msg += ": " + detail;
  const std::string stack = hdf5StackText();
  if (!stack.empty()) msg += " (HDF5: " + stack + ")";
  throw std::runtime_error(msg);
}

Handle check(hid_t id, Handle::Closer close, const Where& where, const char* call) {
  if (id < 0) fail(where, call);
  return Handle(id, close);
}

void check(herr_t status, const Where& where, const char* call) {
  if (status < 0) fail(where, call);
}

namespace {

Handle datasetCreateList(std::size_t n, int gzip_level, const Where& where) {
  Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, where, "H5Pcreate");
  // Filters need chunks, and a chunk must not be empty: empty datasets stay contiguous.
  if (gzip_level > 0 && n > 0) {
    const hsize_t chunk = std::min<hsize_t>(n, hsize_t{1} << 16);
    check(H5Pset_chunk(dcpl.get(), 1, &chunk), where, "H5Pset_chunk");
    check(H5Pset_shuffle(dcpl.get()), where, "H5Pset_shuffle"); // helps deflate on doubles
    check(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(std::min(gzip_level, 9))), where,
          "H5Pset_deflate");
  }
  return dcpl;
}

} // namespace

void writeDataset(hid_t parent, const char* name, hid_t file_type, hid_t mem_type,
                  const void* data, std::size_t n, int gzip_level, const Where& where) {
  const Where here{where.file, where.object + "/" + name};
  const hsize_t dims = n;
  Handle space = check(H5Screate_simple(1, &dims, nullptr), H5Sclose, here, "H5Screate_simple");
  Handle dcpl = datasetCreateList(n, gzip_level, here);
  Handle dset = check(H5Dcreate2(parent, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(),
                                 H5P_DEFAULT),
                      H5Dclose, here, "H5Dcreate2");
  if (n > 0)
    check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), here, "H5Dwrite");
}

std::size_t datasetLength(hid_t parent, const char* name, const Where& where) {
  const Where here{where.file, where.object + "/" + name};
  if (H5Lexists(parent, name, H5P_DEFAULT) <= 0) fail(here, "H5Lexists", "no such dataset");
  Handle dset = check(H5Dopen2(parent, name, H5P_DEFAULT), H5Dclose, here, "H5Dopen2");
  Handle space = check(H5Dget_space(dset.get()), H5Sclose, here, "H5Dget_space");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank != 1) fail(here, "H5Sget_simple_extent_ndims", "rank " + std::to_string(rank) + ", expected 1");
  hsize_t dims = 0;
  check(H5Sget_simple_extent_dims(space.get(), &dims, nullptr), here, "H5Sget_simple_extent_dims");
  return static_cast<std::size_t>(dims);
}

void readDataset(hid_t parent, const char* name, hid_t mem_type, void* data, std::size_t n,
                 const Where& where) {
  const std::size_t len = datasetLength(parent, name, where);
  const Where here{where.file, where.object + "/" + name};
  if (len != n)
    fail(here, "H5Dread", std::to_string(len) + " values, expected " + std::to_string(n));
  if (n == 0) return;
  Handle dset = check(H5Dopen2(parent, name, H5P_DEFAULT), H5Dclose, here, "H5Dopen2");
  check(H5Dread(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), here, "H5Dread");
}

void writeAttribute(hid_t obj, const char* name, hid_t file_type, hid_t mem_type,
                    const void* value, const Where& where) {
  const Where here{where.file, where.object + "@" + name};
  if (H5Aexists(obj, name) > 0) check(H5Adelete(obj, name), here, "H5Adelete");
  Handle space = check(H5Screate(H5S_SCALAR), H5Sclose, here, "H5Screate");
  Handle attr = check(H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      H5Aclose, here, "H5Acreate2");
  check(H5Awrite(attr.get(), mem_type, value), here, "H5Awrite");
}

void readAttribute(hid_t obj, const char* name, hid_t mem_type, void* value,
                   const Where& where) {
  const Where here{where.file, where.object + "@" + name};
  if (H5Aexists(obj, name) <= 0) fail(here, "H5Aexists", "no such attribute");
  Handle attr = check(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, here, "H5Aopen");
  Handle space = check(H5Aget_space(attr.get()), H5Sclose, here, "H5Aget_space");
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count != 1)
    fail(here, "H5Sget_simple_extent_npoints", std::to_string(count) + " values, expected 1");
  check(H5Aread(attr.get(), mem_type, value), here, "H5Aread");
}

namespace {

struct StepScan {
  std::size_t count = 0;
  std::size_t max_index = 0;
};

herr_t scanStep(hid_t, const char* name, const H5L_info_t*, void* client) {
  const std::string_view prefix = "Step#";
  const std::string_view s = name;
  if (s.size() <= prefix.size() || s.substr(0, prefix.size()) != prefix) return 0;
  std::size_t index = 0;
  const char* first = s.data() + prefix.size();
  const char* last = s.data() + s.size();
  const auto [end, ec] = std::from_chars(first, last, index);
  if (ec != std::errc() || end != last) return 0; // e.g. "Step#backup": not a step
  auto* scan = static_cast<StepScan*>(client);
  scan->max_index = std::max(scan->max_index, index);
  ++scan->count;
  return 0;
}

} // namespace

std::size_t countStepGroups(hid_t file, const Where& where) {
  StepScan scan;
  hsize_t position = 0;
  check(H5Literate(file, H5_INDEX_NAME, H5_ITER_NATIVE, &position, scanStep, &scan), where,
        "H5Literate");
  if (scan.count > 0 && scan.max_index + 1 != scan.count)
    fail(where, "H5Literate",
         std::to_string(scan.count) + " step groups but the largest is Step#" +
             std::to_string(scan.max_index) + "; expected Step#0..Step#" +
             std::to_string(scan.count - 1));
  return scan.count;
}

} // namespace isph2::h5
