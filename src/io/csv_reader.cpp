#include "io/csv_reader.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace isph2 {

namespace {

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

[[noreturn]] void badLine(const std::string& path, std::size_t line_no, const std::string& what) {
  throw std::runtime_error("readCsv: '" + path + "' line " + std::to_string(line_no) + ": " + what);
}

std::vector<double> parseRow(std::string_view line, std::size_t n_columns,
                             const std::string& path, std::size_t line_no) {
  const std::vector<std::string_view> fields = splitFields(line);
  if (fields.size() != n_columns)
    badLine(path, line_no, std::to_string(fields.size()) + " values, expected " +
                               std::to_string(n_columns));
  std::vector<double> row(n_columns);
  for (std::size_t c = 0; c < n_columns; ++c) {
    const std::string_view text = trim(fields[c]);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), row[c]);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
      std::string what = "'"; // built stepwise: GCC 12 warns falsely on "'" + std::string(...)
      what.append(text).append("' in column ").append(std::to_string(c)).append(" is not a number");
      badLine(path, line_no, what);
    }
  }
  return row;
}

} // namespace

std::size_t CsvTable::columnIndex(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == name) return c;
  std::string have;
  for (const auto& col : columns) have += (have.empty() ? "" : ", ") + col;
  throw std::out_of_range("CsvTable: no column '" + name + "' (columns: " + have + ")");
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const std::size_t c = columnIndex(name);
  std::vector<double> values;
  values.reserve(rows.size());
  for (const auto& row : rows) values.push_back(row[c]);
  return values;
}

CsvTable readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("readCsv: cannot open '" + path + "': " + std::strerror(errno));
  CsvTable table;
  bool have_header = false;
  std::string line;
  for (std::size_t line_no = 1; std::getline(in, line); ++line_no) {
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    if (!have_header) {
      for (std::string_view name : splitFields(text)) table.columns.emplace_back(trim(name));
      have_header = true;
      continue;
    }
    table.rows.push_back(parseRow(text, table.columns.size(), path, line_no));
  }
  if (in.bad()) throw std::runtime_error("readCsv: error reading '" + path + "'");
  if (!have_header) throw std::runtime_error("readCsv: '" + path + "' has no header line");
  return table;
}

} // namespace isph2
