// Continuing a run's output files after a restart: the time series are cut back to the
// checkpoint, so that what the restarted run appends makes them the same as an uninterrupted
// run's (steps written after the checkpoint by the first run, which died or was stopped,
// are dropped and computed again).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace isph2 {

/// Deletes the last step groups of an H5Part file while their step attribute exceeds
/// last_step (or they are incomplete), so that H5PartWriter's Append mode continues after
/// last_step. Returns the step attribute of the last group left, -1 when none is left.
/// Throws std::runtime_error naming the file.
std::int64_t truncateH5PartAfter(const std::string& path, std::int64_t last_step);

/// Rewrites a CSV file written by CsvWriter keeping its header, which must equal columns
/// (else std::runtime_error), and the complete rows whose first value is <= last_key (a
/// partial last line, as a killed process leaves, is dropped). The rewrite goes through
/// "<path>.tmp" and a rename. Returns the number of rows kept.
std::size_t truncateCsvAfter(const std::string& path, const std::vector<std::string>& columns,
                             double last_key);

} // namespace isph2
