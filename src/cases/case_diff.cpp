// Key-by-key comparison of two case documents (case_diff.hpp).
#include "cases/case_diff.hpp"

#include "cases/toml_text.hpp"

#include <toml++/toml.h>

#include <map>

namespace isph2 {
namespace {

bool ignored(const std::string& key) {
  return key == "time.end" || key == "output" || key.rfind("output.", 0) == 0 ||
         key == "case.name" || key == "case.description";
}

/// Every value of the document by dotted key; arrays (fluid blocks) are one value.
void flatten(const toml::table& t, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  for (auto&& [k, v] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (ignored(key))
      continue;
    if (const auto* sub = v.as_table())
      flatten(*sub, key, out);
    else
      out[key] = toml_text::inlineText(v);
  }
}

bool parse(std::string_view text, const char* which, std::map<std::string, std::string>& out,
           std::vector<std::string>& differences) {
  try {
    flatten(toml::parse(text, std::string_view(which)), "", out);
    return true;
  } catch (const toml::parse_error& e) {
    differences.push_back(std::string("the ") + which + " case text does not parse (" +
                          std::string(e.description()) + ")");
    return false;
  }
}

} // namespace

std::vector<std::string> caseDifferences(std::string_view before, std::string_view now) {
  std::vector<std::string> differences;
  std::map<std::string, std::string> a, b;
  const bool parsed_before = parse(before, "checkpoint's", a, differences);
  const bool parsed_now = parse(now, "current", b, differences); // both, to report both
  if (!parsed_before || !parsed_now)
    return differences;
  for (const auto& [key, value] : b) {
    const auto it = a.find(key);
    if (it == a.end())
      differences.push_back(key + " = " + value + " added (not in the checkpoint's case)");
    else if (it->second != value)
      differences.push_back(key + " = " + value + " (checkpoint: " + it->second + ")");
  }
  for (const auto& [key, value] : a)
    if (!b.count(key))
      differences.push_back(key + " removed (checkpoint: " + value + ")");
  return differences;
}

} // namespace isph2
