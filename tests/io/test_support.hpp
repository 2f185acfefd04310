// Shared by the io tests: a scratch directory private to this test process.
#pragma once

#include <string>

namespace isph2::test {

/// Path of a file in the scratch directory (created on first use). The directory name
/// includes the process id, so parallel ctest runs and several build trees do not collide;
/// main() removes it when the tests finish.
std::string tempPath(const std::string& name);
/// Removes the scratch directory, if it was created.
void removeTempDir();

} // namespace isph2::test
