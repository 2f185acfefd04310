// The bad-input table tests/cases/bad_inputs.txt (its header describes the format), read
// for the loader test (tests/cases) and the VTK source test (tests/vtk); the Python module's
// test reads it with tests/python/bad_input_table.py.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace isph2test {

struct BadInputRow {
  std::string what;
  int line = 0;           ///< in the table file
  bool file_row = false;  ///< always read from a file named `name`
  std::string name;       ///< file rows
  bool missing = false;   ///< file rows: no such file
  bool directory = false; ///< file rows: a directory of that name
  std::string text;       ///< the case text
  std::vector<std::string> sets;
  std::vector<std::string> expected;      ///< parts of the message besides the file name
  std::vector<std::string> file_expected; ///< instead of `expected` when read from a file

  const std::vector<std::string>& expectedFromFile() const {
    return file_expected.empty() ? expected : file_expected;
  }
};

namespace detail {

[[noreturn]] inline void tableError(const std::string& where, const std::string& why) {
  throw std::runtime_error(where + ": " + why);
}

/// Splits a line into bare words and double-quoted strings (escapes decoded). Quoted
/// tokens are marked by a leading '"' kept in `quoted`.
inline void tokenize(const std::string& line, const std::string& where,
                     std::vector<std::string>& tokens, std::vector<bool>& quoted) {
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ' || line[i] == '\t') {
      ++i;
      continue;
    }
    std::string tok;
    if (line[i] != '"') {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t')
        tok += line[i++];
      tokens.push_back(tok);
      quoted.push_back(false);
      continue;
    }
    for (++i;; ++i) {
      if (i >= line.size())
        tableError(where, "unterminated string");
      const char c = line[i];
      if (c == '"')
        break;
      if (c != '\\') {
        tok += c;
        continue;
      }
      const char e = i + 1 < line.size() ? line[++i] : '\0';
      if (e == 'n') {
        tok += '\n';
      } else if (e == 't') {
        tok += '\t';
      } else if (e == '"' || e == '\\') {
        tok += e;
      } else if (e == 'x' && i + 2 < line.size()) {
        tok += static_cast<char>(std::stoi(line.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else {
        tableError(where, std::string("unknown escape \\") + e);
      }
    }
    ++i;
    tokens.push_back(tok);
    quoted.push_back(true);
  }
}

/// Applies an EDIT starting at tokens[k]; returns the index after it.
inline std::size_t edit(const std::vector<std::string>& t, std::size_t k, const std::string& base,
                        const std::string& where, std::string& text) {
  const auto arg = [&](std::size_t n) -> const std::string& {
    if (k + n >= t.size())
      tableError(where, t[k] + " needs " + std::to_string(n) + " argument(s)");
    return t[k + n];
  };
  const auto find = [&](const std::string& s) {
    const auto at = base.find(s);
    if (at == std::string::npos)
      tableError(where, "\"" + s + "\" is not in the base case");
    return at;
  };
  const std::string& op = t[k];
  if (op == "valid") {
    text = base;
    return k + 1;
  }
  if (op == "replace") {
    text = base;
    text.replace(find(arg(1)), arg(1).size(), arg(2));
    return k + 3;
  }
  if (op == "append" || op == "prepend") {
    text = op == "append" ? base + arg(1) : arg(1) + base;
    return k + 2;
  }
  if (op == "cut_before") {
    text = base.substr(0, find(arg(1)));
    return k + 2;
  }
  if (op == "cut_after") {
    text = base.substr(0, find(arg(1)) + std::stoul(arg(2)));
    return k + 3;
  }
  if (op == "literal") {
    text = arg(1);
    return k + 2;
  }
  tableError(where, "unknown edit '" + op + "'");
}

inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    tableError(path, "cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace detail

/// The base case of the table (bad_inputs_base.toml in the table's directory).
inline std::string badInputBase(const std::string& table_path) {
  const auto slash = table_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : table_path.substr(0, slash);
  return detail::readAll(dir + "/bad_inputs_base.toml");
}

/// Every row of the table; throws std::runtime_error naming table:line for a malformed row.
inline std::vector<BadInputRow> readBadInputTable(const std::string& table_path) {
  const std::string base = badInputBase(table_path);
  std::istringstream in(detail::readAll(table_path));
  std::vector<BadInputRow> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = table_path + ":" + std::to_string(number);
    std::vector<std::string> t;
    std::vector<bool> quoted;
    detail::tokenize(line, where, t, quoted);
    if (t.empty() || (!quoted[0] && t[0][0] == '#'))
      continue;
    if (!quoted[0] || t.size() < 2)
      detail::tableError(where, "a row starts with its quoted name and an edit");
    BadInputRow row;
    row.what = t[0];
    row.line = number;
    std::size_t k = 1;
    if (t[k] == "file" && !quoted[k]) {
      if (k + 2 >= t.size())
        detail::tableError(where, "file needs a name and its content");
      row.file_row = true;
      row.name = t[k + 1];
      k += 2;
      if (t[k] == "missing" || t[k] == "directory") {
        (t[k] == "missing" ? row.missing : row.directory) = true;
        ++k;
      } else {
        k = detail::edit(t, k, base, where, row.text);
      }
    } else {
      k = detail::edit(t, k, base, where, row.text);
    }
    std::vector<std::string>* list = nullptr;
    for (; k < t.size(); ++k) {
      if (!quoted[k] && t[k] == "set" && k + 1 < t.size()) {
        row.sets.push_back(t[++k]);
      } else if (!quoted[k] && t[k] == "expect") {
        list = &row.expected;
      } else if (!quoted[k] && t[k] == "file_expect") {
        list = &row.file_expected;
      } else if (quoted[k] && list) {
        list->push_back(t[k]);
      } else {
        detail::tableError(where, "unexpected '" + t[k] + "'");
      }
    }
    if (row.expected.empty())
      detail::tableError(where, "no expect parts");
    rows.push_back(row);
  }
  return rows;
}

} // namespace isph2test
