#include "io/internal/whole_file.h"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/file_error.h"

namespace gestalt::internal {

std::string ReadWholeFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileError("read", path, EISDIR);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("open", path, errno != 0 ? errno : EIO);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw FileError("read", path, errno != 0 ? errno : EIO);
  return ss.str();
}

}  // namespace gestalt::internal
