// Files that a file names (glTF external buffers, .csg import()): untrusted references, so they
// resolve only inside the folders the reader allows (the referring file's folder by default),
// and only the bytes the reference declares are read.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gestalt::internal {

// `reference` (relative to `folder`, or absolute) as a canonical path, symbolic links
// resolved; throws InvalidInput saying so when it lies outside `folder` and every folder of
// `alsoAllowed`, when it is not a regular file (a device, a pipe, a folder), or when it does
// not exist (FileError).
std::string ConfinedPath(const std::string& folder, const std::string& reference,
                         const std::vector<std::string>& alsoAllowed = {});

// The first `length` bytes of the regular file `path`; FileError when it cannot be read,
// InvalidInput when it holds fewer.
std::string ReadPrefix(const std::string& path, std::uint64_t length);

}  // namespace gestalt::internal
