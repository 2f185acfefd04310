// CsvWriter and readCsv: header, rows, exact round trip of doubles, errors naming the file.
#include "io/csv_reader.hpp"
#include "io/csv_writer.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace isph2;
using isph2::test::tempPath;

namespace {

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

} // namespace

TEST_CASE("CSV: header once, one flushed line per row", "[csv]") {
  const std::string path = tempPath("series.csv");
  CsvWriter csv(path, {"time", "energy", "iterations"});
  csv.writeRow({0.0, 1.5, 12});
  // Flushed: readable before close, as for a running simulation.
  CHECK(readLines(path) == std::vector<std::string>{"time,energy,iterations", "0,1.5,12"});
  const std::vector<double> row = {0.25, -2e-300, 7};
  csv.writeRow(row);
  CHECK(csv.rowsWritten() == 2);
  csv.close();
  CHECK(readLines(path) ==
        std::vector<std::string>{"time,energy,iterations", "0,1.5,12", "0.25,-2e-300,7"});

  const CsvTable table = readCsv(path);
  CHECK(table.columns == csv.columns());
  REQUIRE(table.rows.size() == 2);
  CHECK(table.column("energy") == std::vector<double>{1.5, -2e-300});
  CHECK_THROWS_WITH(table.column("mass"), Catch::Contains("mass") && Catch::Contains("energy"));
}

TEST_CASE("CSV: doubles round-trip exactly", "[csv]") {
  const std::string path = tempPath("precision.csv");
  std::vector<double> values = {1.0 / 3.0,
                                0.1 + 0.2,
                                std::nextafter(1.0, 2.0),
                                -0.0,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::lowest(),
                                std::numeric_limits<double>::epsilon(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                6.02214076e23};
  std::vector<std::string> columns;
  for (std::size_t c = 0; c < values.size(); ++c) // append, not "c" + ...: GCC 12 -Wrestrict
    columns.push_back(std::string("c").append(std::to_string(c)));         // false positive
  {
    CsvWriter csv(path, columns);
    csv.writeRow(values);
    for (int k = 1; k < 200; ++k) {
      std::vector<double> row(values.size());
      for (std::size_t c = 0; c < row.size(); ++c) row[c] = std::sin(k * 1.7 + c) * std::pow(10.0, k % 40 - 20);
      csv.writeRow(row);
    }
  }
  const CsvTable table = readCsv(path);
  REQUIRE(table.rows.size() == 200);
  for (std::size_t c = 0; c < values.size(); ++c) {
    INFO("column " << c << " value " << values[c]);
    if (std::isnan(values[c]))
      CHECK(std::isnan(table.rows[0][c]));
    else
      CHECK(same(table.rows[0][c], values[c]));
  }
  for (int k = 1; k < 200; ++k)
    for (std::size_t c = 0; c < values.size(); ++c)
      CHECK(same(table.rows[static_cast<std::size_t>(k)][c],
                 std::sin(k * 1.7 + c) * std::pow(10.0, k % 40 - 20)));
}

TEST_CASE("CSV: errors name the file and the value", "[csv][errors]") {
  const std::string bad = "/nonexistent-dir-isph2/diagnostics.csv";
  CHECK_THROWS_WITH(CsvWriter(bad, {"t"}), Catch::Contains(bad) && Catch::Contains("No such file"));

  const std::string path = tempPath("errors.csv");
  CHECK_THROWS_AS(CsvWriter(path, {}), std::invalid_argument);
  CHECK_THROWS_WITH(CsvWriter(path, {"a", "a"}), Catch::Contains("duplicate column 'a'"));
  CHECK_THROWS_WITH(CsvWriter(path, {"a,b"}), Catch::Contains("'a,b'"));

  CsvWriter csv(path, {"a", "b"});
  CHECK_THROWS_WITH(csv.writeRow({1.0}), Catch::Contains(path) && Catch::Contains("1 values, expected 2"));
  csv.close();
  CHECK_THROWS_WITH(csv.writeRow({1.0, 2.0}), Catch::Contains("no file is open"));

  std::ofstream(path) << "# reference data\nt,p\n0,1\n0.5,x1\n";
  CHECK_THROWS_WITH(readCsv(path), Catch::Contains(path) && Catch::Contains("line 4") &&
                                       Catch::Contains("'x1'"));
  CHECK_THROWS_WITH(readCsv(bad), Catch::Contains(bad));
}

TEST_CASE("CSV: reader skips comments and blank lines", "[csv]") {
  const std::string path = tempPath("reference.csv");
  std::ofstream(path) << "# from the paper, digitised\n\n t , p \n0, 1.5\n\n# gap\n1 ,2\n";
  const CsvTable table = readCsv(path);
  CHECK(table.columns == std::vector<std::string>{"t", "p"});
  CHECK(table.column("p") == std::vector<double>{1.5, 2.0});
}
