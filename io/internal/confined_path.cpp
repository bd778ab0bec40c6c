#include "io/internal/confined_path.h"

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>

#include "io/file_error.h"
#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

namespace fs = std::filesystem;

// True when canonical `p` is `root` or below it (component-wise, so /a/bc is not below /a/b).
bool Inside(const fs::path& p, const fs::path& root) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q) {
    if (r->empty()) continue;  // a trailing separator
    if (q == p.end() || *q != *r) return false;
  }
  return true;
}

}  // namespace

std::string ConfinedPath(const std::string& folder, const std::string& reference, const std::vector<std::string>& alsoAllowed) {
  const fs::path base = fs::path(folder.empty() ? "." : folder);
  const fs::path joined = fs::path(reference).is_absolute() ? fs::path(reference) : base / reference;
  std::error_code ec;
  const fs::path resolved = fs::canonical(joined, ec);
  if (ec) throw FileError("open", joined.string(), ec.value());
  bool allowed = false;
  for (const std::string& root : alsoAllowed) allowed = allowed || Inside(resolved, fs::weakly_canonical(root));
  const fs::path home = fs::canonical(base, ec);
  allowed = allowed || (!ec && Inside(resolved, home));
  if (!allowed) {
    throw InvalidInput("'" + reference + "' resolves to '" + resolved.string() + "', outside the folder '" +
                       (ec ? base.string() : home.string()) + "' of the file that names it (untrusted references stay inside it)");
  }
  if (!fs::is_regular_file(resolved, ec)) throw InvalidInput("'" + reference + "' is not a regular file");
  return resolved.string();
}

std::string ReadPrefix(const std::string& path, std::uint64_t length) {
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("open", path, errno != 0 ? errno : EIO);
  std::string out;
  constexpr std::uint64_t kChunk = 1 << 20;  // grow with what is really there, not the claim
  while (out.size() < length && in) {
    const std::size_t at = out.size();
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(kChunk, length - at));
    out.resize(at + n);
    in.read(out.data() + at, static_cast<std::streamsize>(n));
    out.resize(at + static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw FileError("read", path, errno != 0 ? errno : EIO);
  if (out.size() < length) {
    throw InvalidInput("'" + path + "' holds " + std::to_string(out.size()) + " bytes, fewer than the " + std::to_string(length) + " declared");
  }
  return out;
}

}  // namespace gestalt::internal
