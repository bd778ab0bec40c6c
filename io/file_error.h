// FileError: a file that cannot be opened, read or written, with the reason the system gave
// (errno) and the path, so callers can tell a missing file from a folder or a permission
// (Python raises it as an OSError: FileNotFoundError when the file is missing).
#pragma once

#include <string>

#include "kernel/core/error.h"

namespace gestalt {

class FileError : public Error {
 public:
  // what(): "cannot <action> '<path>': <strerror(errorNumber)>", or "cannot write '<path>':
  // the folder '<parent>' does not exist" when that is why a file cannot be created.
  FileError(const std::string& action, const std::string& path, int errorNumber);
  const std::string& path() const { return path_; }
  int errorNumber() const { return errorNumber_; }
  const std::string& reason() const { return reason_; }  // what() after "cannot <action> '<path>': "

 private:
  FileError(const std::string& action, const std::string& path, int errorNumber, std::string reason);
  std::string path_;
  int errorNumber_;
  std::string reason_;
};

}  // namespace gestalt
