// libFuzzer harness for the case loader (scripts/fuzz.sh). Properties checked on any bytes:
//  1. loadCaseText either succeeds or throws CaseError: any other exception, a crash, a hang
//     or undefined behaviour (the build has ASan + UBSan) is a finding;
//  2. a case that loads round-trips: its effective TOML (the copy written as case.toml)
//     loads again and gives the same document, so a run can always be repeated from it;
//  3. a case that loads and is small (a few thousand particles) builds its particles
//     without an exception: what validate() accepts, the scene builder can build.
// Input that starts with "#set " uses the rest of its first line as one --set override,
// so the fuzzer reaches the override path too (seed: fuzz/seeds/set_override.toml).
#include "cases/case_loader.hpp"
#include "cases/scene_builder.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

namespace {

/// The document without its leading comment lines (they name the source and overrides).
std::string_view body(std::string_view toml) {
  while (toml.starts_with("#")) {
    const auto eol = toml.find('\n');
    toml = eol == std::string_view::npos ? std::string_view() : toml.substr(eol + 1);
  }
  return toml;
}

/// A generous estimate of the particle count (fluid lattice plus tank layers).
double particleEstimate(const isph2::CaseDefinition& d) {
  double n = 0.0;
  for (const auto& b : d.fluid)
    n += (b.size.x() / d.dx + 1.0) * (b.size.y() / d.dx + 1.0);
  if (d.tank)
    n += 8.0 * (d.tank->width + 2.0 * d.tank->height) / d.dx + 64.0;
  return n;
}

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_case_loader: %s\n%s\n", what, detail.c_str());
  std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  isph2::CaseOverrides overrides;
  if (text.starts_with("#set ")) {
    const auto eol = text.find('\n');
    overrides.sets.emplace_back(text.substr(5, eol == std::string_view::npos ? eol : eol - 5));
    text = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
  }
  isph2::LoadedCase loaded;
  try {
    loaded = isph2::loadCaseText(text, "fuzz.toml", overrides);
  } catch (const isph2::CaseError&) {
    return 0; // rejected with a message: the expected outcome for most inputs
  }
  try {
    const isph2::LoadedCase again = isph2::loadCaseText(loaded.effective_toml, "fuzz.toml");
    if (body(again.effective_toml) != body(loaded.effective_toml))
      finding("the effective TOML does not round-trip",
              loaded.effective_toml + "\n---- reloaded as ----\n" + again.effective_toml);
  } catch (const isph2::CaseError& e) {
    finding("the effective TOML of a valid case does not load",
            loaded.effective_toml + "\n---- error ----\n" + e.what());
  }
  if (particleEstimate(loaded.definition) <= 5000.0) {
    try {
      (void)isph2::buildParticles(loaded.definition);
    } catch (const std::exception& e) {
      finding("a valid case does not build its particles",
              loaded.effective_toml + "\n---- error ----\n" + e.what());
    }
  }
  return 0;
}
