// Names of enum values in case files and on the command line: one table per enum, parsed
// and printed the same way everywhere.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace isph2 {

template <class E, std::size_t N>
using EnumNames = std::array<std::pair<E, const char*>, N>;

/// The value named s; throws std::invalid_argument naming s, `what` and the accepted names.
template <class E, std::size_t N>
E parseEnumName(std::string_view s, const EnumNames<E, N>& names, const char* what) {
  for (const auto& [value, text] : names)
    if (s == text)
      return value;
  std::string accepted;
  for (const auto& [value, text] : names)
    accepted += (accepted.empty() ? "" : ", ") + std::string(text);
  throw std::invalid_argument("unknown " + std::string(what) + " \"" + std::string(s) +
                              "\" (accepted: " + accepted + ")");
}

template <class E, std::size_t N>
std::string enumName(E v, const EnumNames<E, N>& names) {
  for (const auto& [value, text] : names)
    if (value == v)
      return text;
  return "?";
}

} // namespace isph2
