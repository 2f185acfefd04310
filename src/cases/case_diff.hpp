// What differs between two case documents, key by key: a restart refuses to continue a
// checkpoint with a different case unless forced (isph2 run --restart ... --force).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace isph2 {

/// Differences between the effective TOML of a checkpointed run (`before`) and of the case
/// given now, one line per dotted key: "resolution.dx = 0.04 (checkpoint: 0.05)", "<key>
/// added", "<key> removed". Keys that do not change the computed states are not compared:
/// time.end (a restart usually runs further), the [output] section (what is written and
/// when), case.name and case.description. Text that does not parse as TOML is one difference.
std::vector<std::string> caseDifferences(std::string_view before, std::string_view now);

} // namespace isph2
