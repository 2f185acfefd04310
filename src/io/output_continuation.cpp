// Cutting time series back to a checkpoint (io/output_continuation.hpp).
#include "io/output_continuation.hpp"

#include "io/h5_util.hpp"
#include "io/h5part_layout.hpp"
#include "particles/fields.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace isph2 {

std::int64_t truncateH5PartAfter(const std::string& path, std::int64_t last_step) {
  h5::QuietErrors quiet;
  const h5::Where where{path, {}};
  h5::Handle file =
      h5::check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, where, "H5Fopen");
  std::size_t count = h5::countStepGroups(file.get(), where);
  std::int64_t last_left = -1;
  while (count > 0) {
    const std::string name = h5part::stepGroupName(count - 1);
    const h5::Where here{path, "/" + name};
    // TimeValue is written last: a group without it is a step cut short.
    const htri_t complete =
        H5Aexists_by_name(file.get(), name.c_str(), h5part::time_value, H5P_DEFAULT);
    h5::check(complete, here, "H5Aexists_by_name");
    std::int64_t step = last_step + 1;
    if (complete > 0) {
      h5::Handle group =
          h5::check(H5Gopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Gclose, here, "H5Gopen2");
      h5::readAttribute(group.get(), field::step, H5T_NATIVE_INT64, &step, here);
    }
    if (step <= last_step) {
      last_left = step;
      break;
    }
    h5::check(H5Ldelete(file.get(), name.c_str(), H5P_DEFAULT), here, "H5Ldelete");
    --count;
  }
  if (file.reset() < 0)
    h5::fail(where, "H5Fclose");
  return last_left;
}

namespace {

/// The row's first value, when the line is a complete row of `columns` values.
bool firstValueOfRow(const std::string& line, std::size_t columns, double& first) {
  std::size_t fields = 1;
  for (const char c : line)
    fields += c == ',';
  if (fields != columns || line.empty())
    return false;
  const char* end = line.data() + line.size();
  const auto comma = line.find(',');
  const char* stop = comma == std::string::npos ? end : line.data() + comma;
  const auto [ptr, ec] = std::from_chars(line.data(), stop, first);
  return ec == std::errc() && ptr == stop;
}

} // namespace

std::size_t truncateCsvAfter(const std::string& path, const std::vector<std::string>& columns,
                             double last_key) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("CSV '" + path + "': cannot open to continue it");
  std::string expected;
  for (std::size_t c = 0; c < columns.size(); ++c)
    expected += (c ? "," : "") + columns[c];
  std::string line;
  if (!std::getline(in, line) || line != expected)
    throw std::runtime_error("CSV '" + path + "': its header is not '" + expected +
                             "', so it is not this run's file");
  std::ostringstream kept;
  kept << line << '\n';
  std::size_t rows = 0;
  // Only lines that end in a newline are complete: getline also returns a cut-off last one.
  while (std::getline(in, line) && !in.eof()) {
    double first = 0.0;
    if (!firstValueOfRow(line, columns.size(), first) || first > last_key)
      break;
    kept << line << '\n';
    ++rows;
  }
  in.close();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << kept.str();
    out.flush();
    if (!out)
      throw std::runtime_error("CSV '" + tmp + "': cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("CSV '" + path + "': cannot replace it with '" + tmp + "'");
  return rows;
}

} // namespace isph2
