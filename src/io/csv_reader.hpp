// readCsv: reads a numeric CSV table such as CsvWriter writes, or reference data to compare
// observables against (lines starting with '#' are comments).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace isph2 {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows; // rows[r][c]

  /// Index of a column; throws std::out_of_range naming the column and the table's columns.
  std::size_t columnIndex(const std::string& name) const;
  /// All values of one column, in row order.
  std::vector<double> column(const std::string& name) const;
};

/// Reads path: the first non-comment line is the header, every further non-empty,
/// non-comment line a row of doubles with one value per column.
/// Throws std::runtime_error naming the file, line number and offending text.
CsvTable readCsv(const std::string& path);

} // namespace isph2
