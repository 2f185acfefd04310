// isph2 run --restart: reading the checkpoint and checking that it belongs to the case.
#pragma once

#include "cases/case_loader.hpp"
#include "io/checkpoint.hpp"

#include <string>

namespace isph2::app {

/// The checkpoint at path, checked against the case given now. Throws std::invalid_argument
/// (bad input, exit 2) naming the file when it cannot be read as a checkpoint, or when the
/// case differs from the checkpoint's (every differing key is listed) and force is false;
/// with force the differences are printed as a warning and the run continues under the
/// case given now.
Checkpoint checkpointForRestart(const std::string& path, const LoadedCase& c, bool force);

} // namespace isph2::app
