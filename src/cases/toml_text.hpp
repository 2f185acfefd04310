// TOML text for values and documents: numbers in shortest round-trip form (toml++ 3.3 as
// built here prints 17 significant digits, 0.005 as 0.0050000000000000001), values on one
// line for messages, documents as [sections] with inline values so they parse back.
// Internal to the case loader.
#pragma once

#include <toml++/toml.h>

#include <charconv>
#include <cstdio>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>

namespace isph2::toml_text {

inline std::string numberText(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v); // shortest round-trip form
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) // keep it a TOML float ("inf" has an n)
    s += ".0";
  return s;
}

inline std::string quotedString(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) { // not allowed raw in TOML
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// A value in TOML syntax on one line: for messages and for the effective document.
inline std::string inlineText(const toml::node& n) {
  if (const auto* t = n.as_table()) {
    std::string out = "{ ";
    bool first = true;
    for (auto&& [k, v] : *t) {
      out += (first ? "" : ", ") + std::string(k.str()) + " = " + inlineText(v);
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i)
      out += (i ? ", " : "") + inlineText(*a->get(i));
    return out + "]";
  }
  if (const auto* f = n.as_floating_point())
    return numberText(f->get());
  if (const auto* s = n.as_string())
    return quotedString(s->get());
  std::ostringstream os; // integers, booleans, dates: toml++ prints them exactly
  n.visit([&](auto&& v) { os << v; });
  return os.str();
}

/// Writes tables as [sections] and everything else inline, so the output parses back.
inline void writeTable(std::ostream& os, const toml::table& t, const std::string& path) {
  bool header = path.empty();
  for (auto&& [k, v] : t) {
    if (v.is_table())
      continue;
    if (!header) {
      os << "\n[" << path << "]\n";
      header = true;
    }
    os << k.str() << " = " << inlineText(v) << "\n";
  }
  for (auto&& [k, v] : t)
    if (const auto* sub = v.as_table()) {
      const std::string sub_path = path.empty() ? std::string(k.str()) : path + "." + std::string(k.str());
      if (sub->empty())
        os << "\n[" << sub_path << "]\n";
      writeTable(os, *sub, sub_path);
    }
}

} // namespace isph2::toml_text
