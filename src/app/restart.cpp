// Checks before a restart (restart.hpp): the file is a checkpoint, and of this case.
#include "app/restart.hpp"

#include "cases/case_diff.hpp"

#include <iostream>
#include <stdexcept>

namespace isph2::app {

Checkpoint checkpointForRestart(const std::string& path, const LoadedCase& c, bool force) {
  Checkpoint ckpt;
  try {
    ckpt = readCheckpoint(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument("--restart " + path + ": cannot restart from it: " + e.what());
  }
  const std::vector<std::string> differences = caseDifferences(ckpt.case_toml, c.effective_toml);
  if (differences.empty())
    return ckpt;
  std::string list;
  for (const auto& d : differences)
    list += "\n  " + d;
  if (!force)
    throw std::invalid_argument(
        "--restart " + path + ": the case " + c.definition.source_file +
        " differs from the one the checkpoint was written with (time.end and [output] may "
        "change; anything else changes the run, so it is refused; --force continues anyway):" +
        list);
  std::cerr << "isph2: warning: --force: continuing " << path << " under a changed case:" << list
            << "\n";
  return ckpt;
}

} // namespace isph2::app
