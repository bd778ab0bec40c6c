#include "io/internal/byte_stream.h"

#include <atomic>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/file_error.h"
#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

constexpr std::size_t kChunkBytes = std::size_t{1} << 20;  // file read / write granularity

}  // namespace

// ---- ByteStream ------------------------------------------------------------------------------

ByteStream::ByteStream(std::string_view bytes, std::string name)
    : name_(std::move(name)), size_(bytes.size()), begin_(bytes.data()), cur_(bytes.data()),
      end_(bytes.data() + bytes.size()) {}

ByteStream::ByteStream(const std::string& path) : name_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw FileError("open", path, errno);
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int err = errno;
    ::close(fd_);
    throw FileError("read", path, err);
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd_);
    throw FileError("read", path, EISDIR);
  }
  if (S_ISREG(st.st_mode)) {
    size_ = static_cast<std::uint64_t>(st.st_size);
    buffer_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(size_, kChunkBytes)));
    begin_ = cur_ = end_ = buffer_.data();
    return;
  }
  // A pipe or device: its size is known only at its end, so read it whole.
  char chunk[1 << 16];
  for (;;) {
    const std::size_t got = ReadSome(chunk, sizeof chunk);
    if (got == 0) break;
    owned_.append(chunk, got);
  }
  ::close(fd_);
  fd_ = -1;
  size_ = owned_.size();
  begin_ = cur_ = owned_.data();
  end_ = begin_ + owned_.size();
}

ByteStream::~ByteStream() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t ByteStream::ReadSome(char* to, std::size_t n) {
  for (;;) {
    const ssize_t got = ::read(fd_, to, n);
    if (got >= 0) return static_cast<std::size_t>(got);
    if (errno != EINTR) throw FileError("read", name_, errno);
  }
}

bool ByteStream::Fill(std::size_t n) {
  if (fd_ < 0) return false;
  const std::size_t have = static_cast<std::size_t>(end_ - cur_);
  const std::uint64_t offset = Offset();
  if (n > Remaining()) return false;
  if (buffer_.size() < n) {
    std::vector<char> bigger(std::max(n, kChunkBytes));
    std::memcpy(bigger.data(), cur_, have);
    buffer_.swap(bigger);
  } else {
    std::memmove(buffer_.data(), cur_, have);
  }
  base_ = offset;
  begin_ = cur_ = buffer_.data();
  end_ = begin_ + have;
  // Fill the whole buffer (fewer system calls), but not beyond the file's size.
  const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(buffer_.size(), Remaining()));
  std::size_t filled = have;
  while (filled < want) {
    const std::size_t got = ReadSome(buffer_.data() + filled, want - filled);
    if (got == 0) {  // the file shrank while we read it
      size_ = base_ + filled;
      break;
    }
    filled += got;
  }
  end_ = begin_ + filled;
  return filled >= n;
}

std::string_view ByteStream::Peek(std::size_t n) {
  const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(n, Remaining()));
  if (static_cast<std::size_t>(end_ - cur_) < want) Fill(want);
  return std::string_view(cur_, std::min<std::size_t>(want, static_cast<std::size_t>(end_ - cur_)));
}

void ByteStream::Skip(std::uint64_t n, const char* what) {
  if (n > Remaining()) FailTruncated(static_cast<std::size_t>(n), what);
  while (n > 0) {
    const std::size_t avail = static_cast<std::size_t>(end_ - cur_);
    if (avail == 0) Need(static_cast<std::size_t>(std::min<std::uint64_t>(n, kChunkBytes)), what);
    const std::size_t step = static_cast<std::size_t>(std::min<std::uint64_t>(n, static_cast<std::uint64_t>(end_ - cur_)));
    cur_ += step;
    n -= step;
  }
}

std::string_view ByteStream::ReadRest() {
  if (fd_ < 0) {
    std::string_view rest(cur_, static_cast<std::size_t>(end_ - cur_));
    base_ += static_cast<std::uint64_t>(end_ - begin_);
    begin_ = cur_ = end_;
    return rest;
  }
  std::string rest;
  rest.resize(static_cast<std::size_t>(Remaining()));
  const std::size_t have = static_cast<std::size_t>(end_ - cur_);
  std::memcpy(rest.data(), cur_, have);
  std::size_t filled = have;
  while (filled < rest.size()) {
    const std::size_t got = ReadSome(rest.data() + filled, rest.size() - filled);
    if (got == 0) break;  // the file shrank while we read it
    filled += got;
  }
  rest.resize(filled);
  base_ = Offset() + filled;
  size_ = base_;
  std::vector<char>().swap(buffer_);
  begin_ = cur_ = end_ = nullptr;
  owned_ = std::move(rest);
  return owned_;
}

void ByteStream::FailAt(std::uint64_t offset, const std::string& message) const {
  FileLocation where;
  where.file = name_;
  where.byteOffset = offset;
  where.hasByteOffset = true;
  throw ParseError(where, message);
}

void ByteStream::FailTruncated(std::size_t n, const char* what) const {
  FailAt(Offset(), std::string("file ends inside ") + what + " (" + std::to_string(n) + " bytes needed, " +
                       std::to_string(Remaining()) + " left)");
}

// ---- ByteSink --------------------------------------------------------------------------------

namespace {

// Copies the complete file open at `fd` (closed here) into `target` in place, so the target's
// hard links, mode and owner stay (the caller then removes the new file).
bool CopyInto(int fd, const std::string& target) {
  const int out = ::open(target.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  bool ok = out >= 0 && ::lseek(fd, 0, SEEK_SET) == 0;
  std::vector<char> chunk(std::size_t{1} << 20);
  while (ok) {
    const ssize_t got = ::read(fd, chunk.data(), chunk.size());
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      ok = got == 0;
      break;
    }
    for (ssize_t done = 0; ok && done < got;) {
      const ssize_t put = ::write(out, chunk.data() + done, static_cast<std::size_t>(got - done));
      if (put < 0 && errno == EINTR) continue;
      ok = put > 0;
      done += put > 0 ? put : 0;
    }
  }
  const int err = errno;
  if (out >= 0) ok = ::close(out) == 0 && ok;
  ::close(fd);
  errno = ok ? 0 : err;
  return ok;
}

}  // namespace

ByteSink::ByteSink(std::string* out) : buffer_(out), used_(out->size()) {}

ByteSink::ByteSink(const std::string& path, bool force) : buffer_(&own_), path_(path) {
  // A symbolic link is followed (the file it names is replaced, the link stays); a device or
  // a pipe (/dev/stdout, /dev/full) is written in place, since nothing can be renamed over it.
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path target(path);
  if (fs::is_symlink(target, ec)) target = fs::weakly_canonical(target, ec);
  const fs::file_status status = fs::status(target, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    fd_ = ::open(target.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  } else {
    static std::atomic<unsigned> counter{0};
    target_ = target.string();
    struct stat old {};
    const bool exists = ::stat(target_.c_str(), &old) == 0;
    // Read-only means no write bit at all: root may write anyway, so the bits decide, not access().
    if (exists && (old.st_mode & 0222) == 0 && !force) throw FileError("write", path, EACCES);
    temp_ = target_ + ".gestalt-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    fd_ = ::open(temp_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, exists ? (old.st_mode & 07777) | 0200 : 0666);
    if (fd_ >= 0 && exists) {
      copyInPlace_ = old.st_nlink > 1;
      // The old file's mode (umask aside) and owner; an owner we may not give is kept as ours.
      if (::fchmod(fd_, old.st_mode & 07777) != 0 || (::fchown(fd_, old.st_uid, old.st_gid) != 0 && errno != EPERM)) {
        const int err = errno;
        ::close(fd_);
        ::unlink(temp_.c_str());
        throw FileError("write", path, err);
      }
    }
  }
  if (fd_ < 0) throw FileError("write", path, errno);
  own_.resize(kChunkBytes);
}

ByteSink::~ByteSink() {
  if (fd_ >= 0) {
    ::close(fd_);
    if (!temp_.empty()) ::unlink(temp_.c_str());
  }
}

void ByteSink::WriteFile(const std::string& path, std::string_view bytes, bool force) {
  ByteSink out(path, force);
  out.Append(bytes);
  out.Finish();
}

void ByteSink::SizeHint(std::size_t bytes) {
  if (fd_ < 0 && buffer_->size() < used_ + bytes) buffer_->resize(used_ + bytes);
}

void ByteSink::Grow(std::size_t n) {
  if (fd_ >= 0) {
    Flush();
    if (own_.size() < n) own_.resize(n);
    return;
  }
  buffer_->resize(std::max({buffer_->size() * 2, used_ + n, std::size_t{4096}}));
}

void ByteSink::Flush() {
  std::size_t done = 0;
  while (done < used_) {
    const ssize_t put = ::write(fd_, own_.data() + done, used_ - done);
    if (put < 0) {
      if (errno == EINTR) continue;
      throw FileError("write", path_, errno);
    }
    done += static_cast<std::size_t>(put);
  }
  used_ = 0;
}

void ByteSink::Append(std::string_view s) {
  char* to = Reserve(s.size());
  std::memcpy(to, s.data(), s.size());
  Commit(to + s.size());
}

void ByteSink::Finish() {
  if (fd_ < 0) {
    buffer_->resize(used_);
    return;
  }
  Flush();
  const int fd = fd_;
  fd_ = -1;
  const bool ok = copyInPlace_ ? CopyInto(fd, target_) : ::close(fd) == 0 && (temp_.empty() || ::rename(temp_.c_str(), target_.c_str()) == 0);
  const int err = errno;
  if (copyInPlace_ || !ok) ::unlink(temp_.c_str());  // copied into the target, or failed
  if (!ok) throw FileError("write", path_, err != 0 ? err : EIO);
}

}  // namespace gestalt::internal
