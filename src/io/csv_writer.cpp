#include "io/csv_writer.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <set>
#include <stdexcept>
#include <utility>

namespace isph2 {

namespace {

std::string systemError(int err) { return err != 0 ? std::string(std::strerror(err)) : "unknown error"; }

void checkColumns(const std::string& path, const std::vector<std::string>& columns) {
  if (columns.empty())
    throw std::invalid_argument("CsvWriter: no columns given for '" + path + "'");
  std::set<std::string> seen;
  for (const std::string& name : columns) {
    if (name.empty())
      throw std::invalid_argument("CsvWriter: empty column name for '" + path + "'");
    // No quoting is done, so such names would shift columns for every reader.
    if (name.find_first_of(",\"\r\n") != std::string::npos)
      throw std::invalid_argument("CsvWriter: column name '" + name + "' for '" + path +
                                  "' contains a comma, quote or line break");
    if (!seen.insert(name).second)
      throw std::invalid_argument("CsvWriter: duplicate column '" + name + "' for '" + path + "'");
  }
}

} // namespace

void appendShortest(std::string& out, double value) {
  std::array<char, 32> buf{}; // shortest round-trip double needs at most 24 characters
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  if (ec != std::errc()) throw std::logic_error("appendShortest: to_chars failed");
  out.append(buf.data(), end);
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns) {
  open(path, std::move(columns));
}

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)), path_(std::move(other.path_)),
      columns_(std::move(other.columns_)), rows_(other.rows_) {}

CsvWriter& CsvWriter::operator=(CsvWriter&& other) noexcept {
  if (this != &other) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = std::exchange(other.file_, nullptr);
    path_ = std::move(other.path_);
    columns_ = std::move(other.columns_);
    rows_ = other.rows_;
  }
  return *this;
}

void CsvWriter::open(const std::string& path, std::vector<std::string> columns) {
  close();
  checkColumns(path, columns);
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr)
    throw std::runtime_error("CsvWriter: cannot open '" + path + "' for writing: " +
                             systemError(errno));
  file_ = file;
  path_ = path;
  columns_ = std::move(columns);
  rows_ = 0;
  std::string header;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (c > 0) header += ',';
    header += columns_[c];
  }
  writeLine(header);
}

void CsvWriter::openAppend(const std::string& path, std::vector<std::string> columns) {
  close();
  checkColumns(path, columns);
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "a");
  if (file == nullptr)
    throw std::runtime_error("CsvWriter: cannot open '" + path +
                             "' for appending: " + systemError(errno));
  file_ = file;
  path_ = path;
  columns_ = std::move(columns);
  rows_ = 0;
}

void CsvWriter::writeRow(std::span<const double> values) {
  if (file_ == nullptr)
    throw std::runtime_error("CsvWriter::writeRow: no file is open (last file: '" + path_ + "')");
  if (values.size() != columns_.size())
    throw std::invalid_argument("CsvWriter: row " + std::to_string(rows_) + " for '" + path_ +
                                "' has " + std::to_string(values.size()) + " values, expected " +
                                std::to_string(columns_.size()));
  std::string line;
  line.reserve(values.size() * 24);
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c > 0) line += ',';
    appendShortest(line, values[c]);
  }
  writeLine(line);
  ++rows_;
}

void CsvWriter::writeRow(std::initializer_list<double> values) {
  writeRow(std::span<const double>(values.begin(), values.size()));
}

void CsvWriter::writeLine(const std::string& line) {
  errno = 0;
  const bool ok = std::fwrite(line.data(), 1, line.size(), file_) == line.size() &&
                  std::fputc('\n', file_) != EOF && std::fflush(file_) == 0;
  if (!ok)
    throw std::runtime_error("CsvWriter: cannot write to '" + path_ + "': " + systemError(errno));
}

void CsvWriter::close() {
  if (file_ == nullptr) return;
  errno = 0;
  const int status = std::fclose(std::exchange(file_, nullptr));
  if (status != 0)
    throw std::runtime_error("CsvWriter: cannot close '" + path_ + "': " + systemError(errno));
}

} // namespace isph2
