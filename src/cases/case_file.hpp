// Reading a case file's bytes, with the checks that come before TOML: the path names a
// readable regular file, the file is not empty and its text is UTF-8. Internal to the case
// loader (case_loader.hpp is the public interface).
#pragma once

#include <string>
#include <string_view>

namespace isph2 {

/// The whole file at path. Throws CaseError "<path>: <why>" when the path is empty, missing,
/// a directory or another non-regular file, unreadable, larger than kMaxCaseFileBytes, or
/// holds nothing but white space.
std::string readCaseFileText(const std::string& path);

/// Case files are small; anything bigger is not one (and would only cost memory).
inline constexpr std::size_t kMaxCaseFileBytes = 16u << 20;

/// Throws CaseError "<source>:<line>:<column>: not UTF-8 text (byte 0x..) in the line of
/// key '<key>'" at the first byte that is not part of a valid UTF-8 sequence. TOML requires
/// UTF-8; saying where the bad byte is beats a parser's generic complaint.
void checkUtf8(std::string_view text, const std::string& source);

} // namespace isph2
