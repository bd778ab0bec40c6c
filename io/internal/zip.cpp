#include "io/internal/zip.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>

#include "io/internal/endian.h"
#include "kernel/core/error.h"
#include "kernel/core/limits.h"

namespace gestalt::internal {
namespace {

constexpr std::uint32_t kLocalHeader = 0x04034b50;
constexpr std::uint32_t kCentralHeader = 0x02014b50;
constexpr std::uint32_t kEndOfDirectory = 0x06054b50;
constexpr std::uint32_t kZip64Locator = 0x07064b50;
constexpr std::uint32_t kZip64End = 0x06064b50;
constexpr std::size_t kLocalHeaderBytes = 30;
constexpr std::size_t kCentralHeaderBytes = 46;
constexpr std::size_t kEndBytes = 22;
constexpr std::uint16_t kStored = 0;
constexpr std::uint16_t kDeflated = 8;
constexpr std::uint32_t kMax32 = 0xFFFFFFFF;
// Deflate expands at most ~1032:1; a larger claim is not believed.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

bool SameName(std::string_view a, std::string_view b) {
  if (a.starts_with('/')) a.remove_prefix(1);
  if (b.starts_with('/')) b.remove_prefix(1);
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](char x, char y) { return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y)); });
}

std::uint32_t Crc(std::string_view data) {
  uLong crc = crc32(0, nullptr, 0);
  for (std::size_t at = 0; at < data.size();) {
    const auto n = static_cast<uInt>(std::min<std::size_t>(data.size() - at, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data.data() + at), n);
    at += n;
  }
  return static_cast<std::uint32_t>(crc);
}

}  // namespace

ZipReader::ZipReader(std::string_view bytes, const ByteStream& in) : bytes_(bytes), in_(in) {
  const std::uint64_t size = bytes.size();
  auto u16 = [&](std::uint64_t at) { return LoadLittle<std::uint16_t>(bytes.data() + at); };
  auto u32 = [&](std::uint64_t at) { return LoadLittle<std::uint32_t>(bytes.data() + at); };
  auto u64 = [&](std::uint64_t at) { return LoadLittle<std::uint64_t>(bytes.data() + at); };
  if (size < 4 || u32(0) != kLocalHeader) {
    in.FailAt(0, "not a ZIP archive (a 3MF file is one; expected the signature PK\\3\\4)");
  }
  // The end-of-directory record: the last 22 bytes plus a comment of up to 64 KiB.
  std::uint64_t end = size;
  for (std::uint64_t at = size >= kEndBytes ? size - kEndBytes + 1 : 0; at-- > 0 && size - at <= kEndBytes + 0xFFFF;) {
    if (u32(at) == kEndOfDirectory) {
      end = at;
      break;
    }
  }
  if (end == size) in.FailAt(size, "the ZIP archive has no end-of-directory record (truncated?)");
  std::uint64_t count = u16(end + 10);
  std::uint64_t directorySize = u32(end + 12);
  std::uint64_t directory = u32(end + 16);
  if (count == 0xFFFF || directorySize == kMax32 || directory == kMax32) {
    if (end < 20 || u32(end - 20) != kZip64Locator) in.FailAt(end, "ZIP64 sizes without a ZIP64 locator before the end record");
    const std::uint64_t end64 = u64(end - 12);
    if (end64 > end - 20 || end - 20 - end64 < 56 || u32(end64) != kZip64End) {
      in.FailAt(end - 12, "the ZIP64 locator points at byte " + std::to_string(end64) + ", where there is no ZIP64 end record");
    }
    count = u64(end64 + 32);
    directorySize = u64(end64 + 40);
    directory = u64(end64 + 48);
  }
  if (directory > end || directorySize > end - directory) {
    in.FailAt(end + 16, "the central directory (" + std::to_string(directorySize) + " bytes at byte " + std::to_string(directory) +
                            ") lies outside the archive");
  }
  if (count > directorySize / kCentralHeaderBytes) in.FailAt(end + 10, std::to_string(count) + " entries cannot fit the central directory");
  std::uint64_t at = directory;
  for (std::uint64_t k = 0; k < count; ++k) {
    if (directory + directorySize - at < kCentralHeaderBytes || u32(at) != kCentralHeader) {
      in.FailAt(at, "expected central directory record " + std::to_string(k) + " of " + std::to_string(count));
    }
    Entry e;
    e.directoryOffset = at;
    e.flags = u16(at + 8);
    e.method = u16(at + 10);
    e.crc = u32(at + 16);
    e.compressedSize = u32(at + 20);
    e.size = u32(at + 24);
    const std::uint64_t nameLength = u16(at + 28), extraLength = u16(at + 30), commentLength = u16(at + 32);
    e.localOffset = u32(at + 42);
    const std::uint64_t next = at + kCentralHeaderBytes + nameLength + extraLength + commentLength;
    if (next > directory + directorySize) in.FailAt(at, "central directory record " + std::to_string(k) + " runs past the directory");
    e.name = std::string(bytes.substr(at + kCentralHeaderBytes, nameLength));
    // ZIP64 extra field: 8-byte values for those 32-bit fields that hold 0xFFFFFFFF, in order.
    for (std::uint64_t x = at + kCentralHeaderBytes + nameLength, xe = x + extraLength; x + 4 <= xe;) {
      const std::uint16_t id = u16(x), length = u16(x + 2);
      if (x + 4 + length > xe) in.FailAt(x, "an extra field of '" + e.name + "' runs past its record");
      if (id == 1) {
        std::uint64_t v = x + 4;
        for (std::uint64_t* field : {&e.size, &e.compressedSize, &e.localOffset}) {
          if (*field != kMax32) continue;
          if (v + 8 > x + 4 + length) in.FailAt(x, "the ZIP64 extra field of '" + e.name + "' is too short");
          *field = u64(v);
          v += 8;
        }
      }
      x += 4 + length;
    }
    entries_.push_back(std::move(e));
    at = next;
  }
}

int ZipReader::Find(std::string_view name) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (SameName(entries_[i].name, name)) return static_cast<int>(i);
  }
  return -1;
}

std::string ZipReader::Extract(int i, std::uint64_t maxBytes) const {
  const Entry& e = entries_[static_cast<std::size_t>(i)];
  const std::string what = "ZIP entry '" + e.name + "'";
  if (e.size > maxBytes) {
    in_.FailAt(e.directoryOffset, what + " inflates to " + Grouped(e.size) + " bytes from " + Grouped(e.compressedSize) +
                                      LimitHint(maxBytes, "bytes", "--max-bytes", "bytes"));
  }
  const std::uint64_t size = bytes_.size();
  if (e.flags & 1) in_.FailAt(e.directoryOffset, what + " is encrypted");
  if (e.method != kStored && e.method != kDeflated) {
    in_.FailAt(e.directoryOffset, what + " uses compression method " + std::to_string(e.method) + " (only stored and deflate are read)");
  }
  if (e.localOffset > size || size - e.localOffset < kLocalHeaderBytes ||
      LoadLittle<std::uint32_t>(bytes_.data() + e.localOffset) != kLocalHeader) {
    in_.FailAt(std::min(e.localOffset, size), "expected the local header of " + what);
  }
  const std::uint64_t data = e.localOffset + kLocalHeaderBytes + LoadLittle<std::uint16_t>(bytes_.data() + e.localOffset + 26) +
                             LoadLittle<std::uint16_t>(bytes_.data() + e.localOffset + 28);
  if (data > size || e.compressedSize > size - data) {
    in_.FailAt(size, "the archive ends inside the " + std::to_string(e.compressedSize) + " bytes of " + what + " (truncated?)");
  }
  const std::string_view packed = bytes_.substr(data, e.compressedSize);
  std::string out;
  if (e.method == kStored) {
    if (e.size != e.compressedSize) in_.FailAt(e.directoryOffset, what + " is stored but its two sizes differ");
    out = std::string(packed);
  } else {
    if (e.size > kMaxDeflateRatio * e.compressedSize + 1024) {
      in_.FailAt(e.directoryOffset, what + " claims " + std::to_string(e.size) + " bytes from " + std::to_string(e.compressedSize) +
                                        ", more than deflate can expand to");
    }
    out.resize(e.size);
    z_stream z{};
    if (inflateInit2(&z, -MAX_WBITS) != Z_OK) throw Error("zlib: inflateInit2 failed");
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    std::uint64_t inLeft = packed.size(), outLeft = out.size();  // not yet handed to zlib
    int rc = Z_OK;
    while (rc == Z_OK) {
      if (z.avail_in == 0 && inLeft > 0) {
        z.avail_in = static_cast<uInt>(std::min<std::uint64_t>(inLeft, 1u << 30));
        inLeft -= z.avail_in;
      }
      if (z.avail_out == 0 && outLeft > 0) {
        z.avail_out = static_cast<uInt>(std::min<std::uint64_t>(outLeft, 1u << 30));
        outLeft -= z.avail_out;
      }
      rc = inflate(&z, Z_NO_FLUSH);
    }
    const std::uint64_t consumed = packed.size() - inLeft - z.avail_in;
    const bool full = outLeft == 0 && z.avail_out == 0;
    inflateEnd(&z);
    if (rc != Z_STREAM_END || !full) {
      in_.FailAt(data + consumed, what + (rc == Z_STREAM_END ? " inflates to fewer bytes than its size says"
                                          : full && rc == Z_BUF_ERROR ? " inflates to more bytes than its size says"
                                                                      : " is not valid deflate data (truncated or corrupt)"));
    }
  }
  if (Crc(out) != e.crc) in_.FailAt(data, what + ": CRC mismatch (the archive is corrupt)");
  return out;
}

void ZipWriter::Add(const std::string& name, std::string_view data) {
  if (data.size() >= kMax32) throw InvalidInput("WriteMesh: the 3MF part '" + name + "' needs " + std::to_string(data.size()) + " bytes, more than ZIP without ZIP64 holds");
  Entry e{name, Crc(data), data.size(), {}};
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw Error("zlib: deflateInit2 failed");
  e.compressed.resize(deflateBound(&z, static_cast<uLong>(data.size())));
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(e.compressed.data());
  z.avail_out = static_cast<uInt>(e.compressed.size());
  const int rc = deflate(&z, Z_FINISH);
  e.compressed.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw Error("zlib: deflate failed for '" + name + "'");
  entries_.push_back(std::move(e));
}

void ZipWriter::Finish(ByteSink& out) {
  std::string directory;
  std::uint64_t offset = 0;
  auto header = [](std::string& to, std::uint32_t signature, const Entry& e, bool central, std::uint64_t localOffset) {
    char h[kCentralHeaderBytes] = {};
    char* p = StoreLittle(h, signature);
    if (central) p = StoreLittle<std::uint16_t>(p, 20);  // version made by
    p = StoreLittle<std::uint16_t>(p, 20);                // version needed: 2.0 (deflate)
    p = StoreLittle<std::uint16_t>(p, 0);                 // flags
    p = StoreLittle<std::uint16_t>(p, kDeflated);
    p = StoreLittle<std::uint16_t>(p, 0);       // time 00:00
    p = StoreLittle<std::uint16_t>(p, 0x0021);  // date 1980-01-01: reproducible files
    p = StoreLittle(p, e.crc);
    p = StoreLittle(p, static_cast<std::uint32_t>(e.compressed.size()));
    p = StoreLittle(p, static_cast<std::uint32_t>(e.size));
    p = StoreLittle(p, static_cast<std::uint16_t>(e.name.size()));
    p = StoreLittle<std::uint16_t>(p, 0);  // extra length
    if (central) {
      p += 10;  // comment length, disk, internal and external attributes: 0
      p = StoreLittle(p, static_cast<std::uint32_t>(localOffset));
    }
    to.append(h, p);
    to += e.name;
  };
  for (const Entry& e : entries_) {
    std::string local;
    header(local, kLocalHeader, e, false, 0);
    header(directory, kCentralHeader, e, true, offset);
    out.Append(local);
    out.Append(e.compressed);
    offset += local.size() + e.compressed.size();
  }
  if (offset + directory.size() >= kMax32) throw InvalidInput("WriteMesh: the 3MF archive would exceed 4 GiB (ZIP64 is not written)");
  char end[kEndBytes] = {};
  char* p = StoreLittle(end, kEndOfDirectory);
  p += 4;  // disk numbers
  p = StoreLittle(p, static_cast<std::uint16_t>(entries_.size()));
  p = StoreLittle(p, static_cast<std::uint16_t>(entries_.size()));
  p = StoreLittle(p, static_cast<std::uint32_t>(directory.size()));
  StoreLittle(p, static_cast<std::uint32_t>(offset));
  out.Append(directory);
  out.Append(std::string_view(end, sizeof end));
}

}  // namespace gestalt::internal
