// glTF 2.0 reader (.gltf JSON with data-URI or external buffers; .glb binary container). Reads
// the default scene (or scene 0): every node's mesh, placed by the node's world transform
// (matrix or translation/rotation/scale), all primitives merged into one Mesh. Positions and
// normals must be float VEC3 accessors; indices unsigned byte, short or int SCALARs (or none).
// Modes TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN are read; points and lines are refused. A
// file without scenes contributes each mesh once, untransformed. Every structural problem is a
// ParseError naming the file and the JSON path (accessors[3], meshes[0].primitives[1]); JSON
// syntax errors give line and column (.gltf) or the byte offset (.glb); GLB framing errors the
// byte offset. KHR_draco_mesh_compression primitives are decoded (draco.cpp); sparse accessors,
// quantized attributes and other required extensions are refused. glTF's unit is the metre: a
// root node's transform is divided by the metres in the unit asked for (the linear part and the
// translation), so our own files' root scale (0.001 for millimetres) becomes exactly 1.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/internal/base64.h"
#include "io/internal/confined_path.h"
#include "io/internal/endian.h"
#include "io/internal/glb.h"
#include "io/internal/mesh_formats.h"
#include "kernel/core/error.h"
#include "kernel/core/limits.h"

namespace gestalt::internal {
namespace {

using Json = nlohmann::json;

// A JSON value for a message: primitives as written, containers by kind (never a deep dump).
std::string Show(const Json& v) { return v.is_primitive() ? v.dump() : v.is_array() ? "an array" : "an object"; }

std::string At(const std::string& array, std::size_t i) { return array + "[" + std::to_string(i) + "]"; }

// The JSON and BIN chunks of a .glb file (header and chunk framing checked).
struct GlbChunks {
  std::string_view json;
  std::uint64_t jsonOffset = 0;
  std::optional<std::string_view> bin;
};

GlbChunks SplitGlb(const ByteStream& in, std::string_view all) {
  if (all.size() < kGlbHeaderBytes) in.FailAt(all.size(), "file ends inside the 12-byte GLB header");
  if (LoadLittle<std::uint32_t>(all.data()) != kGlbMagic) in.FailAt(0, "not a binary glTF file (expected the magic 'glTF')");
  const auto version = LoadLittle<std::uint32_t>(all.data() + 4);
  if (version != kGlbVersion) in.FailAt(4, "GLB version " + std::to_string(version) + ", only 2 is read");
  const auto length = LoadLittle<std::uint32_t>(all.data() + 8);
  if (length > all.size()) {
    in.FailAt(all.size(), "file ends after " + std::to_string(all.size()) + " bytes, the GLB header says " +
                              std::to_string(length));
  }
  if (length < all.size()) in.FailAt(length, "unexpected bytes after the " + std::to_string(length) + " the GLB header claims");
  GlbChunks chunks;
  std::uint64_t at = kGlbHeaderBytes;
  for (int index = 0; at < length; ++index) {
    if (length - at < kGlbChunkHeaderBytes) in.FailAt(length, "file ends inside the header of GLB chunk " + std::to_string(index));
    const std::uint64_t size = LoadLittle<std::uint32_t>(all.data() + at);
    const auto type = LoadLittle<std::uint32_t>(all.data() + at + 4);
    const std::uint64_t data = at + kGlbChunkHeaderBytes;
    if (size > length - data) {
      in.FailAt(length, "GLB chunk " + std::to_string(index) + " claims " + std::to_string(size) + " bytes, the file holds " +
                            std::to_string(length - data) + " after its header");
    }
    if (index == 0 && type != kGlbChunkJson) in.FailAt(at + 4, "the first GLB chunk is not JSON");
    if (index == 0) chunks.json = all.substr(data, size), chunks.jsonOffset = data;
    if (index == 1 && type == kGlbChunkBin) chunks.bin = all.substr(data, size);
    at = data + size;  // other chunk types are ignored, as the specification asks
  }
  if (at == kGlbHeaderBytes) in.FailAt(at, "the GLB file has no JSON chunk");
  return chunks;
}

// "%20" and the like in a relative URI.
std::string PercentDecoded(std::string_view uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    auto hex = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out += static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// An accessor's elements: `count` elements of `elementBytes` each, `stride` apart from `base`
// (nullptr: an accessor without a buffer view, all zeros).
struct AccessorData {
  const char* base = nullptr;
  std::uint64_t count = 0;
  std::uint64_t stride = 0;
  std::uint64_t componentType = 0;
  std::string type;
};

class GltfReader {
 public:
  GltfReader(ByteStream& in, bool glb, const std::string& baseDir, LengthUnit unit, const Limits& limits)
      : in_(in), baseDir_(baseDir), metresPerUnit_(MetresPerUnit(unit)), limits_(limits) {
    const std::string_view all = in.ReadRest();
    std::string_view text = all;
    std::uint64_t textOffset = 0;
    if (glb) {
      const GlbChunks chunks = SplitGlb(in, all);
      text = chunks.json;
      textOffset = chunks.jsonOffset;
      bin_ = chunks.bin;
    }
    try {
      doc_ = Json::parse(text.begin(), text.end());
    } catch (const Json::parse_error& e) {
      FailJson(text, textOffset, glb, e);
    } catch (const Json::exception& e) {  // e.g. a number beyond double's range
      Fail(std::string(glb ? "bad JSON chunk: " : "bad JSON: ") + e.what());
    }
    if (!doc_.is_object()) Fail("the glTF JSON is not an object");
  }

  Mesh Read() {
    const Json& asset = Member(doc_, "asset", "the document");
    const Json& version = Member(asset, "version", "asset");
    if (!version.is_string() || !version.get<std::string>().starts_with("2.")) {
      Fail("asset.version is " + Show(version) + ", only glTF 2.0 is read");
    }
    if (doc_.contains("extensionsRequired")) {
      for (const Json& e : Array(doc_, "extensionsRequired", "the document")) {
        if (e == "KHR_draco_mesh_compression") continue;
        Fail("the file requires the glTF extension " + Show(e) + ", which gestalt does not read");
      }
    }
    Mesh out;
    const Json& scenes = doc_.contains("scenes") ? Array(doc_, "scenes", "the document") : Json::array();
    if (scenes.empty()) {
      if (doc_.contains("meshes")) {
        for (std::size_t i = 0; i < Array(doc_, "meshes", "the document").size(); ++i) {
          Place(i, InUnit(Transform(), At("meshes", i)), At("meshes", i), out);
        }
      }
      return out;
    }
    const std::size_t scene = doc_.contains("scene") ? Index(doc_, "scene", "the document", "scenes") : 0;
    const Json& s = scenes[scene];
    if (!s.is_object()) Fail(At("scenes", scene) + " is not an object");
    if (!s.contains("nodes")) return out;
    std::vector<bool> seen(Top("nodes").size(), false);
    const Json& roots = Array(s, "nodes", At("scenes", scene));
    for (std::size_t k = 0; k < roots.size(); ++k) {
      AddTree(IndexValue(roots[k], At(At("scenes", scene) + ".nodes", k), "nodes"), seen, out);
    }
    return out;
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const { throw ParseError(FileLocation{.file = in_.Name()}, message); }

  [[noreturn]] void FailJson(std::string_view text, std::uint64_t textOffset, bool glb, const Json::parse_error& e) const {
    std::string message = e.what();
    const std::size_t colon = message.find(": ", message.find("column"));
    if (colon != std::string::npos) message = message.substr(colon + 2);
    const std::uint64_t at = e.byte == 0 ? 0 : std::min<std::uint64_t>(e.byte - 1, text.size());
    if (glb) in_.FailAt(textOffset + at, "bad JSON chunk: " + message);
    FileLocation where{.file = in_.Name(), .line = 1, .column = 1};
    for (std::uint64_t i = 0; i < at; ++i) {
      if (text[i] == '\n') ++where.line, where.column = 1;
      else ++where.column;
    }
    throw ParseError(where, "bad JSON: " + message);
  }

  const Json& Member(const Json& obj, const char* key, const std::string& path) const {
    if (!obj.is_object() || !obj.contains(key)) Fail(path + " has no '" + key + "'");
    return obj[key];
  }
  const Json& Array(const Json& obj, const char* key, const std::string& path) const {
    const Json& a = Member(obj, key, path);
    if (!a.is_array()) Fail(path + "." + key + " is not an array");
    return a;
  }
  const Json& Top(const char* key) const {
    static const Json kEmpty = Json::array();
    return doc_.contains(key) ? Array(doc_, key, "the document") : kEmpty;
  }
  // A non-negative integer member, or `fallback` when it is absent and one is given.
  std::uint64_t Unsigned(const Json& obj, const char* key, const std::string& path,
                         std::optional<std::uint64_t> fallback = std::nullopt) const {
    if (fallback && (!obj.is_object() || !obj.contains(key))) return *fallback;
    const Json& v = Member(obj, key, path);
    if (!v.is_number_unsigned()) Fail(path + "." + key + " is " + Show(v) + ", expected a non-negative integer");
    return v.get<std::uint64_t>();
  }
  // `v` as an index into the top-level array `array`.
  std::size_t IndexValue(const Json& v, const std::string& path, const char* array) const {
    if (!v.is_number_unsigned()) Fail(path + " is " + Show(v) + ", expected an index into " + array);
    const std::uint64_t i = v.get<std::uint64_t>();
    if (i >= Top(array).size()) {
      Fail(path + " is " + std::to_string(i) + ", out of range (the file has " + std::to_string(Top(array).size()) + " " +
           array + ")");
    }
    return static_cast<std::size_t>(i);
  }
  std::size_t Index(const Json& obj, const char* key, const std::string& path, const char* array) const {
    return IndexValue(Member(obj, key, path), path + "." + key, array);
  }

  std::string_view Buffer(std::size_t b) {
    if (buffers_.size() <= b) buffers_.resize(Top("buffers").size());
    if (buffers_[b]) return *buffers_[b];
    const std::string path = At("buffers", b);
    const Json& buffer = Top("buffers")[b];
    const std::uint64_t declared = Unsigned(buffer, "byteLength", path);
    std::string_view data;
    if (!buffer.contains("uri")) {
      if (b != 0 || !bin_) Fail(path + " has no uri and is not the BIN chunk of a .glb file");
      data = *bin_;
    } else {
      const Json& uriJson = buffer["uri"];
      if (!uriJson.is_string()) Fail(path + ".uri is not a string");
      const std::string uri = uriJson.get<std::string>();
      if (uri.starts_with("data:")) {
        const std::size_t comma = uri.find(";base64,");
        if (comma == std::string::npos) Fail(path + ": only base64 data URIs are read");
        std::optional<std::string> bytes = Base64Decode(std::string_view(uri).substr(comma + 8));
        if (!bytes) Fail(path + ": the data URI is not valid base64");
        data = owned_.emplace_back(std::move(*bytes));
      } else {
        if (baseDir_.empty()) Fail(path + " is the external file '" + uri + "', which cannot be found when reading from memory");
        if (declared > limits_.bytes) Fail(path + " declares " + Grouped(declared) + " bytes" + LimitHint(limits_.bytes, "bytes", "--max-bytes", "bytes"));
        try {  // only inside the .gltf's folder, and only the declared bytes
          data = owned_.emplace_back(ReadPrefix(ConfinedPath(baseDir_, PercentDecoded(uri)), declared));
        } catch (const Error& e) {
          Fail(path + ": " + e.what());
        }
      }
    }
    if (data.size() < declared) {
      Fail(path + " declares " + std::to_string(declared) + " bytes but holds " + std::to_string(data.size()));
    }
    buffers_[b] = data.substr(0, declared);
    return *buffers_[b];
  }

  // The accessor's bytes, with every offset and length checked against its view and buffer.
  // `maxCount`: the most elements the limits allow (vertices, or three indices per triangle).
  AccessorData Accessor(std::size_t i, const std::string& use, std::uint64_t maxCount) {
    const std::string path = At("accessors", i) + " (" + use + ")";
    const Json& acc = Top("accessors")[i];
    if (!acc.is_object()) Fail(path + " is not an object");
    if (acc.contains("sparse")) Fail(path + " is sparse; sparse accessors are not read");
    AccessorData a;
    a.count = Unsigned(acc, "count", path);
    a.componentType = Unsigned(acc, "componentType", path);
    const Json& type = Member(acc, "type", path);
    a.type = type.is_string() ? type.get<std::string>() : Show(type);
    if (a.count == 0) Fail(path + " has count 0");
    // Vertices and indices become at least one Mesh element each: bounded before anything is
    // allocated (an accessor without a buffer view is all zeros and backed by no bytes at all).
    if (a.count > maxCount) {
      Fail(path + " has count " + Grouped(a.count) + LimitHint(limits_.triangles, "triangles", "--max-triangles", "triangles"));
    }
    const std::uint64_t componentBytes = a.componentType == 5120 || a.componentType == kGltfUnsignedByte ? 1
                                         : a.componentType == 5122 || a.componentType == kGltfUnsignedShort ? 2
                                         : a.componentType == kGltfUnsignedInt || a.componentType == kGltfFloat ? 4 : 0;
    if (componentBytes == 0) Fail(path + " has componentType " + std::to_string(a.componentType) + ", not a glTF component type");
    const std::uint64_t components = a.type == "SCALAR" ? 1 : a.type == "VEC2" ? 2 : a.type == "VEC3" ? 3 : a.type == "VEC4" ? 4
                                     : a.type == "MAT2" ? 4 : a.type == "MAT3" ? 9 : a.type == "MAT4" ? 16 : 0;
    if (components == 0) Fail(path + " has type " + Show(type) + ", not a glTF accessor type");
    const std::uint64_t element = componentBytes * components;
    const std::uint64_t offset = Unsigned(acc, "byteOffset", path, 0);
    a.stride = element;
    if (!acc.contains("bufferView")) return a;  // all zeros
    const std::size_t v = Index(acc, "bufferView", path, "bufferViews");
    const std::string viewPath = At("bufferViews", v);
    a.stride = Unsigned(Top("bufferViews")[v], "byteStride", viewPath, element);
    if (a.stride > 252) Fail(viewPath + " has byteStride " + std::to_string(a.stride) + ", more than glTF's 252");
    if (a.stride < element) Fail(viewPath + " has byteStride " + std::to_string(a.stride) + ", less than the " + std::to_string(element) + "-byte elements of " + path);
    const std::string_view view = ViewBytes(v);
    if (offset > view.size() || a.count > view.size() || a.stride * (a.count - 1) + element > view.size() - offset) {
      Fail(path + ": " + std::to_string(a.count) + " elements from byte " + std::to_string(offset) + " run past the " +
           std::to_string(view.size()) + " bytes of " + viewPath);
    }
    a.base = view.data() + offset;
    return a;
  }

  // The bytes of buffer view `v`, checked against its buffer.
  std::string_view ViewBytes(std::size_t v) {
    const std::string viewPath = At("bufferViews", v);
    const Json& view = Top("bufferViews")[v];
    const std::size_t b = Index(view, "buffer", viewPath, "buffers");
    const std::uint64_t viewOffset = Unsigned(view, "byteOffset", viewPath, 0);
    const std::uint64_t viewLength = Unsigned(view, "byteLength", viewPath);
    const std::string_view bytes = Buffer(b);
    if (viewOffset > bytes.size() || viewLength > bytes.size() - viewOffset) {
      Fail(viewPath + " (bytes " + std::to_string(viewOffset) + " + " + std::to_string(viewLength) + ") runs past the " +
           std::to_string(bytes.size()) + " bytes of " + At("buffers", b));
    }
    return bytes.substr(viewOffset, viewLength);
  }

  // A KHR_draco_mesh_compression primitive: the Draco data replaces the accessors.
  Mesh DracoPrimitive(const Json& draco, const std::string& path) {
    const std::string extPath = path + ".extensions.KHR_draco_mesh_compression";
    const std::string_view bytes = ViewBytes(Index(draco, "bufferView", extPath, "bufferViews"));
    const Json& ids = Member(draco, "attributes", extPath);
    const int position = static_cast<int>(std::min<std::uint64_t>(Unsigned(ids, "POSITION", extPath + ".attributes"), INT32_MAX));
    const int normal = ids.contains("NORMAL") ? static_cast<int>(std::min<std::uint64_t>(Unsigned(ids, "NORMAL", extPath + ".attributes"), INT32_MAX)) : -1;
    try {
      return DecodeDraco(bytes, in_.Name(), position, normal);
    } catch (const ParseError& e) {
      Fail(extPath + ": " + e.message());
    }
  }

  std::vector<Vec3> ReadVec3(std::size_t i, const std::string& use) {
    const AccessorData a = Accessor(i, use, limits_.triangles);
    const std::string path = At("accessors", i) + " (" + use + ")";
    if (a.type != "VEC3" || a.componentType != kGltfFloat) {
      Fail(path + " has type " + a.type + " of componentType " + std::to_string(a.componentType) + ", expected VEC3 of FLOAT (5126)");
    }
    std::vector<Vec3> out(a.count, Vec3::Zero());
    if (a.base == nullptr) return out;
    for (std::uint64_t k = 0; k < a.count; ++k) {
      const char* p = a.base + k * a.stride;
      for (int c = 0; c < 3; ++c) {
        const float f = LoadLittle<float>(p + 4 * c);
        if (!std::isfinite(f)) Fail(path + ": element " + std::to_string(k) + " is not finite");
        out[k][c] = f;
      }
    }
    return out;
  }

  std::vector<std::uint32_t> ReadIndices(std::size_t i, const std::string& use) {
    const AccessorData a = Accessor(i, use, 3 * limits_.triangles);
    if (a.type != "SCALAR" || (a.componentType != kGltfUnsignedByte && a.componentType != kGltfUnsignedShort &&
                               a.componentType != kGltfUnsignedInt)) {
      Fail(At("accessors", i) + " (" + use + ") has type " + a.type + " of componentType " + std::to_string(a.componentType) +
           ", expected SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
    }
    std::vector<std::uint32_t> out(a.count, 0);
    if (a.base == nullptr) return out;
    for (std::uint64_t k = 0; k < a.count; ++k) {
      const char* p = a.base + k * a.stride;
      out[k] = a.componentType == kGltfUnsignedByte ? static_cast<unsigned char>(*p)
               : a.componentType == kGltfUnsignedShort ? LoadLittle<std::uint16_t>(p) : LoadLittle<std::uint32_t>(p);
    }
    return out;
  }

  Mesh Primitive(const Json& prim, const std::string& path) {
    static const char* const kModes[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    const std::uint64_t mode = Unsigned(prim, "mode", path, kGltfTriangles);
    if (mode < 4 || mode > 6) {
      Fail(path + ".mode is " + std::to_string(mode) + (mode < 4 ? std::string(" (") + kModes[mode] + ")" : std::string()) +
           "; only triangles (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN) are read");
    }
    if (prim.is_object() && prim.contains("extensions") && prim["extensions"].is_object() &&
        prim["extensions"].contains("KHR_draco_mesh_compression")) {
      if (mode != kGltfTriangles) Fail(path + ": a Draco-compressed primitive must be TRIANGLES");
      return DracoPrimitive(prim["extensions"]["KHR_draco_mesh_compression"], path);
    }
    const Json& attributes = Member(prim, "attributes", path);
    Mesh m;
    m.positions = ReadVec3(Index(attributes, "POSITION", path + ".attributes", "accessors"), path + " POSITION");
    if (attributes.contains("NORMAL")) {
      m.normals = ReadVec3(Index(attributes, "NORMAL", path + ".attributes", "accessors"), path + " NORMAL");
      if (m.normals.size() != m.positions.size()) {
        Fail(path + " has " + std::to_string(m.normals.size()) + " normals for " + std::to_string(m.positions.size()) + " positions");
      }
    }
    std::vector<std::uint32_t> idx;
    if (prim.contains("indices")) {
      idx = ReadIndices(Index(prim, "indices", path, "accessors"), path + " indices");
    } else {
      if (m.positions.size() > kMaxVertices) Fail(path + " has more vertices than gestalt indexes");
      for (std::uint32_t k = 0; k < m.positions.size(); ++k) idx.push_back(k);
    }
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (idx[k] >= m.positions.size()) {
        Fail(path + ": index " + std::to_string(k) + " is " + std::to_string(idx[k]) + ", out of range (the primitive has " +
             std::to_string(m.positions.size()) + " vertices)");
      }
    }
    if (mode == kGltfTriangles) {
      if (idx.size() % 3 != 0) Fail(path + " has " + std::to_string(idx.size()) + " indices, not a multiple of 3 (TRIANGLES)");
      for (std::size_t k = 0; k < idx.size(); k += 3) m.triangles.push_back({idx[k], idx[k + 1], idx[k + 2]});
    } else {
      for (std::size_t k = 0; k + 2 < idx.size(); ++k) {  // glTF 2.0 section 3.7.2.1
        if (mode == 5) m.triangles.push_back({idx[k], idx[k + 1 + k % 2], idx[k + 2 - k % 2]});
        else m.triangles.push_back({idx[k + 1], idx[k + 2], idx[0]});
      }
    }
    return m;
  }

  // Mesh `i`, read once however many nodes place it.
  const Mesh& MeshAt(std::size_t i) {
    if (meshes_.size() <= i) meshes_.resize(Top("meshes").size());
    if (meshes_[i]) return *meshes_[i];
    const std::string path = At("meshes", i);
    Mesh m;
    const Json& prims = Array(Top("meshes")[i], "primitives", path);
    for (std::size_t p = 0; p < prims.size(); ++p) {
      m.Append(Primitive(prims[p], At(path + ".primitives", p)));
      if (m.TriangleCount() > limits_.triangles) {
        Fail(path + " has " + Grouped(m.TriangleCount()) + " triangles" + LimitHint(limits_.triangles, "triangles", "--max-triangles", "triangles"));
      }
    }
    return *(meshes_[i] = std::move(m));
  }

  // Mesh `i` placed by `world` into `out`, the placement and the triangles counted first.
  void Place(std::size_t i, const Transform& world, const std::string& path, Mesh& out) {
    const Mesh& m = MeshAt(i);
    if (++placements_ > limits_.placements) {
      Fail(path + " is placement " + Grouped(placements_) + LimitHint(limits_.placements, "placements", "--max-placements", "placements"));
    }
    if (out.TriangleCount() + m.TriangleCount() > limits_.triangles) {
      Fail(path + " brings the scene to " + Grouped(out.TriangleCount() + m.TriangleCount()) + " triangles" +
           LimitHint(limits_.triangles, "triangles", "--max-triangles", "triangles"));
    }
    out.Append(world.IsIdentity() ? m : m.Transformed(world));
  }

  // A root transform from metres to the unit asked for: its top three rows divided by the
  // metres per unit (a division, so a scale equal to them gives exactly 1).
  Transform InUnit(const Transform& t, const std::string& path) const {
    if (metresPerUnit_ == 1.0) return t;
    Mat4 m = t.Matrix();
    m.topRows<3>() /= metresPerUnit_;
    if (!m.allFinite()) {
      char perMetre[32];
      std::snprintf(perMetre, sizeof perMetre, "%.6g", 1.0 / metresPerUnit_);
      Fail(path + "'s transform overflows in the unit asked for (" + perMetre + " per metre)");
    }
    return Transform::FromMatrix(m);
  }

  Transform Local(const Json& node, const std::string& path) const {
    auto numbers = [&](const char* key, std::size_t n) {
      const Json& a = Array(node, key, path);
      if (a.size() != n) Fail(path + "." + key + " has " + std::to_string(a.size()) + " numbers, expected " + std::to_string(n));
      std::vector<double> v;
      for (const Json& x : a) {
        if (!x.is_number()) Fail(path + "." + key + " holds " + Show(x) + ", not a number");
        v.push_back(x.get<double>());
      }
      return v;
    };
    try {
      if (node.contains("matrix")) {
        const std::vector<double> v = numbers("matrix", 16);
        Mat4 m;
        for (int k = 0; k < 16; ++k) m(k % 4, k / 4) = v[k];  // column-major
        const Transform t = Transform::FromMatrix(m);
        if (!t.IsAffine()) Fail(path + ".matrix is not affine (its last row is not 0 0 0 1)");
        return t;
      }
      Transform t;
      if (node.contains("translation")) {
        const std::vector<double> v = numbers("translation", 3);
        t = Transform::Translate(Vec3(v[0], v[1], v[2]));
      }
      if (node.contains("rotation")) {
        const std::vector<double> q = numbers("rotation", 4);  // x y z w
        Mat4 r = Mat4::Identity();
        r.topLeftCorner<3, 3>() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
        t = t * Transform::FromMatrix(r);
      }
      if (node.contains("scale")) {
        const std::vector<double> v = numbers("scale", 3);
        t = t * Transform::Scale(Vec3(v[0], v[1], v[2]));
      }
      return t;
    } catch (const InvalidInput& e) {
      Fail(path + ": " + e.what());
    }
  }

  // The tree below node `root`, depth first in document order; iterative, with its depth bounded.
  void AddTree(std::size_t root, std::vector<bool>& seen, Mesh& out) {
    struct Pending {
      std::size_t node;
      Transform parent;
      std::uint32_t depth;
    };
    std::vector<Pending> stack = {{root, Transform(), 0}};
    while (!stack.empty()) {
      const Pending p = stack.back();
      stack.pop_back();
      const std::string path = At("nodes", p.node);
      if (p.depth >= limits_.depth) {
        Fail(path + " is " + std::to_string(p.depth + 1) + " levels of nodes deep" + LimitHint(limits_.depth, "levels", "--max-depth", "depth"));
      }
      if (seen[p.node]) Fail(path + " is reached twice from the scene (a node has at most one parent)");
      seen[p.node] = true;
      const Json& node = Top("nodes")[p.node];
      if (!node.is_object()) Fail(path + " is not an object");
      const Transform world = p.depth == 0 ? InUnit(Local(node, path), path) : p.parent * Local(node, path);
      if (node.contains("mesh")) Place(Index(node, "mesh", path, "meshes"), world, path, out);
      if (node.contains("children")) {
        const Json& children = Array(node, "children", path);
        for (std::size_t k = children.size(); k-- > 0;) {
          stack.push_back({IndexValue(children[k], At(path + ".children", k), "nodes"), world, p.depth + 1});
        }
      }
    }
  }

  ByteStream& in_;
  std::string baseDir_;
  double metresPerUnit_;
  const Limits& limits_;
  std::vector<std::optional<Mesh>> meshes_;
  std::uint64_t placements_ = 0;
  Json doc_;
  std::optional<std::string_view> bin_;
  std::vector<std::optional<std::string_view>> buffers_;
  std::deque<std::string> owned_;  // decoded data URIs and external files
};

}  // namespace

Mesh ReadGltf(ByteStream& in, bool glb, const std::string& baseDir, LengthUnit unit, const Limits& limits) {
  Mesh m = GltfReader(in, glb, baseDir, unit, limits).Read();
  CheckPlacedPositions(m, in.Name());
  return m;
}

}  // namespace gestalt::internal
