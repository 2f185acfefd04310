// The file-level checks of a case file, before it is parsed as TOML (case_file.hpp).
#include "cases/case_file.hpp"

#include "cases/case_loader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace isph2 {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw CaseError((path.empty() ? std::string("(no path)") : path) + ": " + why);
}

/// Length of the valid UTF-8 sequence starting at s[i], or 0 when it is not one (overlong
/// forms, surrogates and code points above U+10FFFF are invalid too, RFC 3629).
std::size_t utf8SequenceLength(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80)
    return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xbf; // allowed range of the second byte
  if (c >= 0xc2 && c <= 0xdf) {
    n = 2;
  } else if (c >= 0xe0 && c <= 0xef) {
    n = 3;
    lo = c == 0xe0 ? 0xa0 : 0x80;
    hi = c == 0xed ? 0x9f : 0xbf;
  } else if (c >= 0xf0 && c <= 0xf4) {
    n = 4;
    lo = c == 0xf0 ? 0x90 : 0x80;
    hi = c == 0xf4 ? 0x8f : 0xbf;
  } else {
    return 0;
  }
  if (i + n > s.size() || byte(i + 1) < lo || byte(i + 1) > hi)
    return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf)
      return 0;
  return n;
}

/// The key of the line holding offset `at`: the text before '=' (trimmed), else the line.
std::string keyOfLine(std::string_view text, std::size_t at) {
  const std::size_t begin =
      text.rfind('\n', at) == std::string_view::npos ? 0 : text.rfind('\n', at) + 1;
  std::string_view line = text.substr(begin, at - begin);
  line = line.substr(0, line.find('='));
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string_view::npos)
    return "";
  line = line.substr(first, line.find_last_not_of(" \t") + 1 - first);
  std::string key;
  for (const char c : line) // only printable ASCII: the message itself must be clean text
    key += (c >= 0x20 && c < 0x7f) ? c : '?';
  return key;
}

} // namespace

void checkUtf8(std::string_view text, const std::string& source) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8SequenceLength(text, i);
    if (n == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x",
                    static_cast<unsigned>(static_cast<unsigned char>(text[i])));
      const std::string key = keyOfLine(text, i);
      throw CaseError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                      ": not UTF-8 text (byte " + hex + ")" +
                      (key.empty() ? "" : " in the line of key '" + key + "'") +
                      "; TOML case files must be UTF-8");
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

std::string readCaseFileText(const std::string& path) {
  if (path.empty())
    fail(path, "no case file given");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    fail(path, "cannot open the case file: " + (ec ? ec.message() : "no such file"));
  if (fs::is_directory(status))
    fail(path, "is a directory, expected a case file (TOML)");
  if (!fs::is_regular_file(status)) // a FIFO would block, a device never ends
    fail(path, "is not a regular file, expected a case file (TOML)");
  if (fs::file_size(path, ec) > kMaxCaseFileBytes && !ec)
    fail(path, "larger than " + std::to_string(kMaxCaseFileBytes >> 20) + " MiB: not a case file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    fail(path, std::string("cannot open the case file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    fail(path, std::string("cannot read the case file: ") + std::strerror(errno));
  const std::string s = text.str();
  if (s.find_first_not_of(" \t\r\n") == std::string::npos)
    fail(path, "the case file is empty (it needs at least [geometry] fluid and "
               "[resolution] dx)");
  return s;
}

LoadedCase loadCaseFile(const std::string& path, const CaseOverrides& overrides) {
  return loadCaseText(readCaseFileText(path), path, overrides);
}

} // namespace isph2
