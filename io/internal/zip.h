// ZIP archives for 3MF (namespace gestalt::internal), with zlib's raw deflate. Reading takes
// stored and deflated entries, ZIP64 sizes and offsets (lib3mf writes them), and checks every
// size against the archive before allocating and every CRC after inflating; writing deflates
// each entry into an archive without ZIP64 (entries and archive below 4 GiB).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/internal/byte_stream.h"

namespace gestalt::internal {

class ZipReader {
 public:
  // Reads the central directory of `bytes` (the whole archive, which must outlive the reader);
  // a ParseError at the byte for anything that is not a well-formed archive.
  ZipReader(std::string_view bytes, const ByteStream& in);

  // The number of entries.
  std::size_t Count() const { return entries_.size(); }
  // The entry named `name` (compared ASCII case-insensitively, without a leading '/'), or -1.
  int Find(std::string_view name) const;
  // The uncompressed bytes of entry `i`; a ParseError when they cannot be extracted or when
  // the entry declares more than `maxBytes` (checked before anything is inflated).
  std::string Extract(int i, std::uint64_t maxBytes) const;

 private:
  struct Entry {
    std::string name;
    std::uint16_t flags = 0, method = 0;
    std::uint32_t crc = 0;
    std::uint64_t compressedSize = 0, size = 0, localOffset = 0;
    std::uint64_t directoryOffset = 0;  // of its central directory record, for messages
  };

  std::string_view bytes_;
  const ByteStream& in_;
  std::vector<Entry> entries_;
};

// Collects entries, then writes the archive.
class ZipWriter {
 public:
  // Deflates `data` as entry `name`; throws InvalidInput beyond 4 GiB.
  void Add(const std::string& name, std::string_view data);
  // Writes all entries and the central directory.
  void Finish(ByteSink& out);

 private:
  struct Entry {
    std::string name;
    std::uint32_t crc = 0;
    std::uint64_t size = 0;
    std::string compressed;
  };
  std::vector<Entry> entries_;
};

}  // namespace gestalt::internal
