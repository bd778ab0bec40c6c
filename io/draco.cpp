// Draco (.drc), through Google's library: the only file that includes its headers. Positions
// and normals are float32 attributes, one value per vertex (a Draco point is a gestalt vertex).
// The encoder quantizes positions to `positionBits` over the bounding box's largest side (the
// box given explicitly, DracoPositionBox) and reorders vertices and triangles (edgebreaker); vertices no triangle uses are dropped. faceIds
// are not stored. A decoded file must be a triangle mesh with a 3-component position
// attribute; anything else, or bytes Draco cannot decode, is a ParseError naming the file.
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>

#include "io/internal/mesh_formats.h"
#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

[[noreturn]] void Fail(const std::string& file, const std::string& message) {
  throw ParseError(FileLocation{.file = file}, message);
}

// Adds a float32 x y z attribute with one value per point.
void AddVec3Attribute(draco::Mesh& dm, draco::GeometryAttribute::Type type, const std::vector<Vec3>& values) {
  draco::GeometryAttribute ga;
  ga.Init(type, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  draco::PointAttribute* att = dm.attribute(dm.AddAttribute(ga, true, static_cast<std::uint32_t>(values.size())));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::array<float, 3> v{static_cast<float>(values[i].x()), static_cast<float>(values[i].y()),
                                 static_cast<float>(values[i].z())};
    att->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), v.data());
  }
}

// The attribute's value at every point as a Vec3; ParseError when it is not 3 finite numbers.
std::vector<Vec3> ReadVec3Attribute(const std::string& in, const draco::Mesh& dm, const draco::PointAttribute& att,
                                    const char* what) {
  if (att.num_components() != 3) {
    Fail(in, std::string("the ") + what + " attribute has " + std::to_string(att.num_components()) + " components, expected 3");
  }
  std::vector<Vec3> out(dm.num_points());
  for (std::uint32_t p = 0; p < dm.num_points(); ++p) {
    std::array<double, 3> v{};
    if (!att.ConvertValue<double>(att.mapped_index(draco::PointIndex(p)), 3, v.data())) {
      Fail(in, std::string("the ") + what + " of point " + std::to_string(p) + " cannot be read as numbers");
    }
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
      Fail(in, std::string("the ") + what + " of point " + std::to_string(p) + " is not a finite number");
    }
    out[p] = Vec3(v[0], v[1], v[2]);
  }
  return out;
}

}  // namespace

Mesh ReadDraco(ByteStream& in) { return DecodeDraco(in.ReadRest(), in.Name()); }

Mesh DecodeDraco(std::string_view bytes, const std::string& in, int positionId, int normalId) {
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok()) Fail(in, "not a Draco file (" + type.status().error_msg_string() + ")");
  if (type.value() != draco::TRIANGULAR_MESH) Fail(in, "the Draco file holds a point cloud, not a triangle mesh");
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) Fail(in, "Draco cannot decode the mesh: " + decoded.status().error_msg_string());
  const std::unique_ptr<draco::Mesh> dm = std::move(decoded).value();
  auto attribute = [&](draco::GeometryAttribute::Type type, int id) {
    return id < 0 ? dm->GetNamedAttribute(type) : dm->GetAttributeByUniqueId(static_cast<std::uint32_t>(id));
  };
  const draco::PointAttribute* position = attribute(draco::GeometryAttribute::POSITION, positionId);
  if (position == nullptr) {
    Fail(in, positionId < 0 ? "the Draco mesh has no position attribute" : "the Draco mesh has no attribute " + std::to_string(positionId));
  }
  Mesh mesh;
  mesh.positions = ReadVec3Attribute(in, *dm, *position, "position");
  const draco::PointAttribute* normal = attribute(draco::GeometryAttribute::NORMAL, normalId);
  if (normal == nullptr && normalId >= 0) Fail(in, "the Draco mesh has no attribute " + std::to_string(normalId));
  if (normal != nullptr) mesh.normals = ReadVec3Attribute(in, *dm, *normal, "normal");
  mesh.triangles.reserve(dm->num_faces());
  for (std::uint32_t f = 0; f < dm->num_faces(); ++f) {
    const draco::Mesh::Face& face = dm->face(draco::FaceIndex(f));
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      t[k] = face[k].value();
      if (t[k] >= dm->num_points()) {
        Fail(in, "triangle " + std::to_string(f) + " uses point " + std::to_string(t[k]) + ", the mesh has " +
                     std::to_string(dm->num_points()));
      }
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

void CheckDracoOptions(int positionBits, int normalBits) {
  auto check = [](int bits, const char* what) {
    if (bits < 0 || bits > 30) {
      throw InvalidInput(std::string("WriteMesh: ") + what + " is " + std::to_string(bits) + ", expected 0 (none) to 30");
    }
  };
  check(positionBits, "dracoPositionBits");
  check(normalBits, "dracoNormalBits");
}

namespace {

// What Draco makes of a float option: Options stores it as std::to_string (6 decimals) and
// parses it back, so an explicit origin or range must be a float that survives that trip.
float ThroughOptions(float x) { return std::strtof(std::to_string(x).c_str(), nullptr); }

// The largest float with at most 6 decimals that stays itself through Draco's options and
// is <= x (dir -1) or >= x (dir +1).
float OptionValue(double x, int dir) {
  double d = (dir < 0 ? std::floor(x * 1e6) : std::ceil(x * 1e6)) / 1e6;
  for (;;) {
    float f = static_cast<float>(d);
    for (int i = 0; i < 8 && ThroughOptions(f) != f; ++i) f = ThroughOptions(f);
    if (ThroughOptions(f) == f && (dir < 0 ? static_cast<double>(f) <= x : static_cast<double>(f) >= x)) return f;
    d += dir * std::max(1e-6, std::abs(d) * 1e-7);
  }
}

}  // namespace

DracoBox DracoPositionBox(const Mesh& mesh) {
  DracoBox box;
  if (mesh.positions.empty()) return box;
  const BBox b = mesh.Bounds();
  double side = 0.0;
  for (int c = 0; c < 3; ++c) {
    box.origin[c] = OptionValue(b.min[c], -1);
    side = std::max(side, b.max[c] - static_cast<double>(box.origin[c]));
  }
  box.range = OptionValue(std::max(side, 1e-6), +1);
  // origin + range, computed in float32 as Draco does, must reach the largest coordinate.
  for (int c = 0; c < 3; ++c)
    while (static_cast<double>(box.origin[c] + box.range) < b.max[c]) box.range = OptionValue(box.range + 1e-6 + box.range * 1e-7, +1);
  return box;
}

void WriteDraco(const Mesh& mesh, int positionBits, int normalBits, const DracoBox& box, ByteSink& out) {
  draco::Mesh dm;
  dm.set_num_points(static_cast<std::uint32_t>(mesh.positions.size()));
  AddVec3Attribute(dm, draco::GeometryAttribute::POSITION, mesh.positions);
  if (!mesh.normals.empty()) AddVec3Attribute(dm, draco::GeometryAttribute::NORMAL, mesh.normals);
  dm.SetNumFaces(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    dm.SetFace(draco::FaceIndex(static_cast<std::uint32_t>(f)),
               {draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
  }
  draco::Encoder encoder;
  if (positionBits > 0) {
    encoder.SetAttributeExplicitQuantization(draco::GeometryAttribute::POSITION, positionBits, 3, box.origin.data(), box.range);
  }
  if (normalBits > 0) encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, normalBits);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(dm, &buffer);
  if (!status.ok()) throw Error("WriteMesh: Draco cannot encode the mesh: " + status.error_msg_string());
  out.Append(std::string_view(buffer.data(), buffer.size()));
}

}  // namespace gestalt::internal
