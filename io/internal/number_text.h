// Fast decimal output for the text writers (namespace gestalt::internal): std::to_chars
// without a precision gives the shortest decimal that reads back to the same double, which is
// what makes the ASCII round trips exact.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>

namespace gestalt::internal {

// Enough room for any double in shortest form ("-2.2250738585072014e-308" is 24 bytes).
constexpr std::size_t kMaxDoubleChars = 32;
// Enough room for any uint64 in decimal.
constexpr std::size_t kMaxIntegerChars = 24;

// Writes the shortest round-trip decimal of `v` at `to`; returns the byte after it.
inline char* WriteDouble(char* to, double v) { return std::to_chars(to, to + kMaxDoubleChars, v).ptr; }

// Writes `v` in decimal at `to`; returns the byte after it.
inline char* WriteInteger(char* to, std::uint64_t v) { return std::to_chars(to, to + kMaxIntegerChars, v).ptr; }

// Writes "x y z" (shortest round-trip decimals separated by spaces); returns the byte after it.
template <typename V>
char* WriteTriple(char* to, const V& p) {
  to = WriteDouble(to, p[0]);
  *to++ = ' ';
  to = WriteDouble(to, p[1]);
  *to++ = ' ';
  return WriteDouble(to, p[2]);
}

}  // namespace gestalt::internal
