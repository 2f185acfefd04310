// The subcommands of isph2. Each returns the process exit code (see exitcodes below) and
// lets CaseError / std::invalid_argument escape for main() to report as bad input.
#pragma once

#include "cases/case_loader.hpp"

#include <optional>
#include <string>

namespace isph2::app {

namespace exitcode {
inline constexpr int success = 0;
inline constexpr int other_error = 1; ///< I/O and anything unexpected
inline constexpr int bad_input = 2;   ///< case file, overrides, command line
inline constexpr int numerical_failure = 3;
inline constexpr int interrupted = 130; ///< SIGINT, after the state was written
} // namespace exitcode

/// The case file and the command-line changes to it, shared by run and info.
struct CaseArguments {
  std::string case_path;
  CaseOverrides overrides;
};

/// isph2 run: simulate and write DIR/{case.toml, diagnostics.csv, observables.csv,
/// particles.h5}. out_dir empty: out/<case name>.
int runCommand(const CaseArguments& args, const std::string& out_dir);

/// isph2 info: particle counts, dt and its limits, neighbours and memory estimates.
int infoCommand(const CaseArguments& args);

} // namespace isph2::app
