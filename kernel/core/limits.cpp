#include "kernel/core/limits.h"

namespace gestalt {

std::string Grouped(std::uint64_t n) {
  std::string digits = std::to_string(n);
  for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3) digits.insert(static_cast<std::size_t>(at), ",");
  return digits;
}

std::string LimitHint(std::uint64_t limit, const char* unit, const char* option, const char* key) {
  return " (limit " + Grouped(limit) + " " + unit + ": " + option + " N, Python limits={'" + key + "': N})";
}

}  // namespace gestalt
