#include "io/file_error.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

namespace gestalt {
namespace {

std::string Reason(const std::string& action, const std::string& path, int err) {
  if (err == ENOENT && action == "write") {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty() && !std::filesystem::exists(parent, ec)) {
      return "the folder '" + parent.string() + "' does not exist";
    }
  }
  return std::strerror(err);
}

}  // namespace

FileError::FileError(const std::string& action, const std::string& path, int errorNumber)
    : FileError(action, path, errorNumber, Reason(action, path, errorNumber)) {}

FileError::FileError(const std::string& action, const std::string& path, int errorNumber, std::string reason)
    : Error("cannot " + action + " '" + path + "': " + reason), path_(path), errorNumber_(errorNumber),
      reason_(std::move(reason)) {}

}  // namespace gestalt
