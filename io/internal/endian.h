// Loads and stores of little- and big-endian scalars at unaligned addresses
// (namespace gestalt::internal). memcpy compiles to a plain move; the swap to one bswap.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace gestalt::internal {

// `v` with its bytes reversed (T is an integer or floating-point scalar of 1, 2, 4 or 8 bytes).
template <typename T>
T ByteSwapped(T v) {
  if constexpr (sizeof(T) == 1) {
    return v;
  } else {
    using U = std::conditional_t<sizeof(T) == 2, std::uint16_t, std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>;
    U u = std::bit_cast<U>(v);
    if constexpr (sizeof(T) == 2) u = __builtin_bswap16(u);
    if constexpr (sizeof(T) == 4) u = __builtin_bswap32(u);
    if constexpr (sizeof(T) == 8) u = __builtin_bswap64(u);
    return std::bit_cast<T>(u);
  }
}

// The T stored at `p` in the given byte order.
template <typename T>
T Load(const char* p, bool bigEndian) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return bigEndian != (std::endian::native == std::endian::big) ? ByteSwapped(v) : v;
}

// The little-endian T stored at `p`.
template <typename T>
T LoadLittle(const char* p) {
  return Load<T>(p, false);
}

// Stores `v` little-endian at `p`; returns the byte after it.
template <typename T>
char* StoreLittle(char* p, T v) {
  if constexpr (std::endian::native == std::endian::big) v = ByteSwapped(v);
  std::memcpy(p, &v, sizeof v);
  return p + sizeof v;
}

}  // namespace gestalt::internal
