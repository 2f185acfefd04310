// CsvWriter: a time series as CSV (diagnostics.csv, observables.csv): one header of named
// columns, then rows of doubles in shortest round-trip form, each row flushed so a crashed or
// still-running simulation leaves a readable file.
#pragma once

#include <cstdio>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace isph2 {

class CsvWriter {
public:
  CsvWriter() = default;
  /// Same as open(path, columns).
  CsvWriter(const std::string& path, std::vector<std::string> columns);
  ~CsvWriter(); // closes; errors on close are swallowed here, call close() to see them
  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&& other) noexcept;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Creates/truncates path and writes the header line.
  /// Throws std::invalid_argument for an empty, duplicate or unquotable column name (one
  /// with a comma, quote or line break), std::runtime_error naming the file when it cannot
  /// be opened or written.
  void open(const std::string& path, std::vector<std::string> columns);
  /// Opens an existing file written with the same columns for appending rows (no header is
  /// written; see truncateCsvAfter in io/output_continuation.hpp). Throws like open().
  void openAppend(const std::string& path, std::vector<std::string> columns);
  /// Writes one row; values.size() must equal columns().size() (else std::invalid_argument).
  /// Each value is written in the shortest form that reads back to the same double
  /// (nan, inf and -inf as such). Flushes. Throws std::runtime_error naming the file.
  void writeRow(std::span<const double> values);
  void writeRow(std::initializer_list<double> values);
  /// Closes the file; throws std::runtime_error naming the file if the last write fails.
  void close();

  bool isOpen() const { return file_ != nullptr; }
  const std::string& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rowsWritten() const { return rows_; }

private:
  void writeLine(const std::string& line);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<std::string> columns_;
  std::size_t rows_ = 0;
};

/// Appends the shortest text that std::from_chars/strtod reads back to exactly value.
void appendShortest(std::string& out, double value);

} // namespace isph2
