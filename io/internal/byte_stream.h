// Byte input and output for the mesh readers and writers (namespace gestalt::internal).
//
// ByteStream is a window over memory or over a file read in 1 MiB chunks, so a binary reader
// never holds the whole file; it knows the total size up front (to check header counts before
// allocating) and the absolute byte offset of its cursor (for error messages). ByteSink
// collects output in a large buffer and either flushes it to a file or grows a string.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gestalt::internal {

// Sequential input over memory or a file. Every failure is a ParseError naming the byte offset.
class ByteStream {
 public:
  // Reads `bytes`, which must outlive the stream; `name` appears in error messages.
  ByteStream(std::string_view bytes, std::string name);
  // Opens `path`; throws Error (with strerror) when it cannot be opened or read.
  explicit ByteStream(const std::string& path);
  ~ByteStream();
  ByteStream(const ByteStream&) = delete;
  ByteStream& operator=(const ByteStream&) = delete;

  // The file name used in error messages.
  const std::string& Name() const { return name_; }
  // Total size of the input in bytes.
  std::uint64_t Size() const { return size_; }
  // Absolute offset of the cursor.
  std::uint64_t Offset() const { return base_ + static_cast<std::uint64_t>(cur_ - begin_); }
  // Bytes between the cursor and the end of the input.
  std::uint64_t Remaining() const { return size_ - Offset(); }

  // A pointer to `n` contiguous bytes at the cursor (not consumed); a ParseError saying the
  // input ends inside `what` when fewer than `n` bytes remain.
  const char* Need(std::size_t n, const char* what) {
    if (static_cast<std::size_t>(end_ - cur_) < n && !Fill(n)) FailTruncated(n, what);
    return cur_;
  }
  // Consumes `n` bytes; only after Need(n) or Peek() showed them.
  void Advance(std::size_t n) { cur_ += n; }
  // Up to `n` bytes at the cursor (fewer at the end of the input), not consumed.
  std::string_view Peek(std::size_t n);
  // Consumes `n` bytes, which may lie beyond the current window; ParseError when the input is shorter.
  void Skip(std::uint64_t n, const char* what);
  // The rest of the input as one view, consumed (a file is read into memory for this).
  std::string_view ReadRest();

  // Throws ParseError at absolute byte `offset`.
  [[noreturn]] void FailAt(std::uint64_t offset, const std::string& message) const;

 private:
  bool Fill(std::size_t n);
  [[noreturn]] void FailTruncated(std::size_t n, const char* what) const;
  std::size_t ReadSome(char* to, std::size_t n);

  std::string name_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::uint64_t base_ = 0;  // absolute offset of begin_
  const char* begin_ = nullptr;
  const char* cur_ = nullptr;
  const char* end_ = nullptr;
  std::vector<char> buffer_;  // the window, in file mode
  std::string owned_;         // a non-regular file read whole, or the rest for ReadRest()
};

// Output to a file or a string through a large buffer. The writers reserve space, write into
// it with memcpy / std::to_chars and commit, so no per-value stream operator is involved.
class ByteSink {
 public:
  // Appends to `*out`.
  explicit ByteSink(std::string* out);
  // Writes a new file beside `path` (`path`.gestalt-<pid>-<n>), complete before the old file
  // changes, so a failed write loses nothing. Finish() then renames it over `path` with the
  // old file's mode and owner, or, when the old file has other hard links, copies it into the
  // old file in place (the links keep sharing it). A file without write permission bits is
  // refused (FileError EACCES, also for root) unless `force`. A symbolic link is followed;
  // a device or pipe (/dev/stdout) is written in place. Throws Error (with strerror) when the
  // file cannot be created.
  explicit ByteSink(const std::string& path, bool force = false);
  // Closes the file; a file whose Finish() did not run is removed (no half-written files, and
  // `path` keeps what it held).
  ~ByteSink();
  ByteSink(const ByteSink&) = delete;
  ByteSink& operator=(const ByteSink&) = delete;

  // Tells the sink the total size to expect (a string reserves it once).
  void SizeHint(std::size_t bytes);
  // A pointer where up to `n` bytes may be written; Commit() says how many were.
  char* Reserve(std::size_t n) {
    if (buffer_->size() - used_ < n) Grow(n);
    return buffer_->data() + used_;
  }
  // Marks the bytes up to `end` (inside the last Reserve()) as written.
  void Commit(char* end) { used_ = static_cast<std::size_t>(end - buffer_->data()); }
  // Writes `s`.
  void Append(std::string_view s);
  // Writes the bytes of a whole file to `path` through a ByteSink (replaced only when complete).
  static void WriteFile(const std::string& path, std::string_view bytes, bool force = false);
  // Flushes, closes and renames the new file to the path; throws Error naming the file when
  // writing fails (the new file is removed, the old one stays).
  void Finish();

 private:
  void Grow(std::size_t n);
  void Flush();

  std::string* buffer_;  // *out in memory mode, own_ in file mode
  std::string own_;
  std::size_t used_ = 0;
  int fd_ = -1;
  std::string path_;    // as given, for messages
  std::string target_;  // the file to replace (path_ with symbolic links followed)
  std::string temp_;    // the new file beside it until Finish() renames it; empty: in place
  bool copyInPlace_ = false;  // the target has other hard links: copied into it, not renamed over it
};

}  // namespace gestalt::internal
