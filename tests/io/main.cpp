// Catch2 main for the io tests; it also removes the scratch files they write.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "test_support.hpp"

#include <unistd.h>

#include <filesystem>
#include <system_error>

namespace isph2::test {

namespace {
std::filesystem::path scratchDir() {
  return std::filesystem::temp_directory_path() /
         ("isph2_io_tests_" + std::to_string(static_cast<long>(::getpid())));
}
} // namespace

std::string tempPath(const std::string& name) {
  const std::filesystem::path dir = scratchDir();
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void removeTempDir() {
  std::error_code ignored; // leftovers in /tmp are not worth failing a test run for
  std::filesystem::remove_all(scratchDir(), ignored);
}

} // namespace isph2::test

int main(int argc, char* argv[]) {
  const int failed = Catch::Session().run(argc, argv);
  isph2::test::removeTempDir();
  return failed;
}
