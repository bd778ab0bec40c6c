// The bytes of a whole file, for the readers that parse text at once (.csg, .bpt).
#pragma once

#include <string>

namespace gestalt::internal {

// Throws FileError (io/file_error.h) with the system's reason: missing, a folder, no permission.
std::string ReadWholeFile(const std::string& path);

}  // namespace gestalt::internal
