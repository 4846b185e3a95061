// FNV-1a, 64 bit (Fowler, Noll, Vo): a stable fingerprint of a text for file
// names and checkpoint checks, not a security hash.
//
// Two offset bases are in use and must stay as they are, since each names
// files already written: the checkpoints' parameter fingerprint uses the
// standard basis, the calibration cache's file names a basis one digit
// shorter (1469598103934665603), which it has used since its first cache.
// Changing either would refuse every checkpoint or recalibrate every cached
// case.
#pragma once

#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>

namespace floe
{
  /// The standard FNV-1a 64-bit offset basis.
  inline constexpr std::uint64_t fnv1a_standard_basis = 14695981039346656037ull;
  /// The calibration cache's basis (see above).
  inline constexpr std::uint64_t fnv1a_calibration_cache_basis = 1469598103934665603ull;

  /// The FNV-1a hash of text from the given basis, as 16 lower-case hex digits.
  inline std::string fnv1a_hex(const std::string &text, std::uint64_t basis = fnv1a_standard_basis)
  {
    std::uint64_t h = basis;
    for (const unsigned char c : text)
      {
        h ^= c;
        h *= 1099511628211ull; // the 64-bit FNV prime
      }
    std::ostringstream hex;
    hex << std::hex << std::setw(16) << std::setfill('0') << h;
    return hex.str();
  }
} // namespace floe
