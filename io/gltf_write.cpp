// glTF 2.0 writer: one scene, one node, one mesh with one TRIANGLES primitive. The node scales
// the mesh's numbers to glTF's metres (0.001 for millimetres; none for metres), so positions are
// the model's numbers rounded to float32 and the reader's conversion back is exact. One buffer holds
// float32 positions (with the min/max glTF requires), uint32 indices and float32 normals when
// the mesh has them; .gltf embeds it as a base64 data URI (one self-contained file), .glb as
// the BIN chunk. Unused vertices are kept; faceIds are not stored. A mesh without triangles
// is written as a scene without nodes (glTF accessors cannot be empty).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>
#include <string>

#include "io/internal/base64.h"
#include "io/internal/endian.h"
#include "io/internal/glb.h"
#include "io/internal/mesh_formats.h"
#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

using Json = nlohmann::json;

constexpr int kArrayBuffer = 34962;         // bufferView target: vertex attributes
constexpr int kElementArrayBuffer = 34963;  // bufferView target: indices

void AppendVec3s(const std::vector<Vec3>& v, std::string& bin) {
  const std::size_t at = bin.size();
  bin.resize(at + 12 * v.size());
  char* p = bin.data() + at;
  for (const Vec3& x : v) {
    for (int c = 0; c < 3; ++c) p = StoreLittle(p, static_cast<float>(x[c]));
  }
}

// Adds a bufferView over bin[offset, end) and an accessor over it; returns the accessor index.
std::size_t AddAccessor(Json& doc, std::size_t offset, std::size_t end, int target, Json accessor) {
  const std::size_t view = doc["bufferViews"].size();
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", end - offset}, {"target", target}});
  accessor["bufferView"] = view;
  doc["accessors"].push_back(std::move(accessor));
  return doc["accessors"].size() - 1;
}

// The document and its binary buffer.
Json Document(const Mesh& mesh, LengthUnit unit, std::string& bin) {
  Json doc = {{"asset", {{"version", "2.0"}, {"generator", "gestalt"}}}, {"scene", 0}};
  if (mesh.triangles.empty()) {
    doc["scenes"] = Json::array({Json::object()});
    return doc;
  }
  doc["scenes"] = Json::array({{{"nodes", {0}}}});
  Json node = {{"mesh", 0}};
  const double metres = MetresPerUnit(unit);
  if (metres != 1.0) node["scale"] = {metres, metres, metres};
  doc["nodes"] = Json::array({node});
  doc["bufferViews"] = Json::array();
  doc["accessors"] = Json::array();
  std::array<float, 3> lo, hi;
  lo.fill(std::numeric_limits<float>::infinity());
  hi.fill(-std::numeric_limits<float>::infinity());
  for (const Vec3& p : mesh.positions) {
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], static_cast<float>(p[c])), hi[c] = std::max(hi[c], static_cast<float>(p[c]));
  }
  AppendVec3s(mesh.positions, bin);
  Json attributes = {{"POSITION", AddAccessor(doc, 0, bin.size(), kArrayBuffer,
                                              {{"componentType", kGltfFloat}, {"count", mesh.positions.size()},
                                               {"type", "VEC3"}, {"min", lo}, {"max", hi}})}};
  const std::size_t indicesAt = bin.size();
  bin.resize(indicesAt + 12 * mesh.triangles.size());
  char* p = bin.data() + indicesAt;
  for (const Triangle& t : mesh.triangles) {
    for (std::uint32_t v : t) p = StoreLittle(p, v);
  }
  const std::size_t indices = AddAccessor(doc, indicesAt, bin.size(), kElementArrayBuffer,
                                          {{"componentType", kGltfUnsignedInt}, {"count", 3 * mesh.triangles.size()}, {"type", "SCALAR"}});
  if (!mesh.normals.empty()) {
    const std::size_t normalsAt = bin.size();
    AppendVec3s(mesh.normals, bin);
    attributes["NORMAL"] = AddAccessor(doc, normalsAt, bin.size(), kArrayBuffer,
                                       {{"componentType", kGltfFloat}, {"count", mesh.normals.size()}, {"type", "VEC3"}});
  }
  doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", attributes}, {"indices", indices}, {"mode", kGltfTriangles}}})}}});
  doc["buffers"] = Json::array({{{"byteLength", bin.size()}}});
  return doc;
}

void AppendChunk(std::uint32_t type, std::string data, char pad, ByteSink& out) {
  data.resize((data.size() + 3) / 4 * 4, pad);
  char header[kGlbChunkHeaderBytes];
  StoreLittle(StoreLittle(header, static_cast<std::uint32_t>(data.size())), type);
  out.Append(std::string_view(header, sizeof header));
  out.Append(data);
}

}  // namespace

void WriteGltf(const Mesh& mesh, bool glb, LengthUnit unit, ByteSink& out) {
  std::string bin;
  Json doc = Document(mesh, unit, bin);
  if (!glb) {
    if (doc.contains("buffers")) doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + Base64Encode(bin);
    out.Append(doc.dump());
    out.Append("\n");
    return;
  }
  const std::string json = doc.dump();
  const std::size_t total = kGlbHeaderBytes + kGlbChunkHeaderBytes + (json.size() + 3) / 4 * 4 +
                            (bin.empty() ? 0 : kGlbChunkHeaderBytes + (bin.size() + 3) / 4 * 4);
  if (total > UINT32_MAX) throw InvalidInput("WriteMesh: the mesh needs " + std::to_string(total) + " bytes of GLB, more than its 4 GiB limit");
  out.SizeHint(total);
  char header[kGlbHeaderBytes];
  StoreLittle(StoreLittle(StoreLittle(header, kGlbMagic), kGlbVersion), static_cast<std::uint32_t>(total));
  out.Append(std::string_view(header, sizeof header));
  AppendChunk(kGlbChunkJson, json, ' ', out);
  if (!bin.empty()) AppendChunk(kGlbChunkBin, std::move(bin), '\0', out);
}

}  // namespace gestalt::internal
