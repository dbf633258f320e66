// SHA-256 (FIPS 180-4) of a byte string, for gain-file checksums and content hashes.
// Standard library only; no heap beyond the returned string.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace tras::runtime {

/// The 32-byte SHA-256 digest of `bytes`.
std::array<std::uint8_t, 32> sha256(std::string_view bytes);
/// The digest as 64 lower-case hex digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace tras::runtime
