#include "kernel/core/error.h"

namespace gestalt {
namespace {

std::string Describe(const FileLocation& at, const std::string& message) {
  std::string s = at.file.empty() ? std::string("<input>") : at.file;
  if (at.line > 0) {
    s += ':';
    s += std::to_string(at.line);
    if (at.column > 0) {
      s += ':';
      s += std::to_string(at.column);
    }
  } else if (at.hasByteOffset) {
    s += ": byte ";
    s += std::to_string(at.byteOffset);
  }
  s += ": ";
  s += message;
  return s;
}

}  // namespace

ParseError::ParseError(FileLocation where, const std::string& message)
    : Error(Describe(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace gestalt
