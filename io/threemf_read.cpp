// 3MF reader (3MF core specification 1.x): a ZIP archive whose model part (named by
// _rels/.rels, else 3D/3dmodel.model) is XML. Every build item is read, its object placed by
// the item's transform and, for an object of components, each component's; all of them are
// merged into one Mesh in the unit asked for (the model's unit attribute converts; millimeter
// is the default; the same unit is not scaled). Objects of type "support" and "other" in the build are left out. Metadata,
// materials and other extensions' elements are ignored; a model that requires the slice,
// beam-lattice or volumetric extension (they change the geometry) and components or items in
// other model parts (production extension p:path) are refused. Errors are ParseErrors: at the
// byte for the archive, at "file.3mf/part:line:column" for the XML.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string>

#include "io/internal/mesh_formats.h"
#include "io/internal/xml_scanner.h"
#include "io/internal/zip.h"
#include "kernel/core/error.h"
#include "kernel/core/limits.h"

namespace gestalt::internal {
namespace {

using Event = XmlScanner::Event;

constexpr std::string_view kModelRelationship = "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel";
constexpr std::string_view kDefaultModelPart = "3D/3dmodel.model";

// The model part: the target of the 3D model relationship in _rels/.rels, else the default name.
std::string ModelPart(const ZipReader& zip, const ByteStream& in, const Limits& limits) {
  const int rels = zip.Find("_rels/.rels");
  if (rels < 0) return std::string(kDefaultModelPart);
  const std::string text = zip.Extract(rels, limits.bytes);
  XmlScanner x(text, in.Name() + "/_rels/.rels");
  for (Event e = x.Next(); e != Event::kDone; e = x.Next()) {
    if (e == Event::kStart && x.LocalName() == "Relationship" && x.AttributeText("Type") == kModelRelationship) {
      const std::optional<std::string> target = x.AttributeText("Target");
      if (!target || target->empty()) x.Fail("the 3D model relationship has no Target");
      return target->front() == '/' ? target->substr(1) : *target;
    }
  }
  return std::string(kDefaultModelPart);
}

LengthUnit FileUnit(const XmlScanner& x) {
  const std::optional<std::string> unit = x.AttributeText("unit");
  if (!unit) return LengthUnit::kMillimetre;
  for (LengthUnit u : {LengthUnit::kMicron, LengthUnit::kMillimetre, LengthUnit::kCentimetre, LengthUnit::kMetre,
                       LengthUnit::kInch, LengthUnit::kFoot}) {
    if (*unit == ThreeMfUnitName(u)) return u;
  }
  x.FailAttribute("unit", "unit=\"" + *unit + "\" is not a 3MF unit (micron, millimeter, centimeter, inch, foot, meter)");
}

// The `transform` attribute "m00 m01 m02 m10 m11 m12 m20 m21 m22 m30 m31 m32" (row vectors:
// p' = p M, the translation in the last row), or the identity.
Transform ReadTransform(const XmlScanner& x) {
  const std::optional<std::string_view> text = x.Attribute("transform");
  if (!text) return Transform();
  double m[12];
  const char* p = text->data();
  const char* end = p + text->size();
  for (double& v : m) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
    if (p < end && *p == '+') ++p;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc() || !std::isfinite(v)) x.FailAttribute("transform", "transform=\"" + std::string(*text) + "\" is not 12 finite numbers");
    p = next;
  }
  while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
  if (p != end) x.FailAttribute("transform", "transform=\"" + std::string(*text) + "\" has more than 12 numbers");
  Mat4 t = Mat4::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t(r, c) = m[3 * c + r];
    t(r, 3) = m[9 + r];
  }
  try {
    return Transform::FromMatrix(t);
  } catch (const InvalidInput& e) {
    x.FailAttribute("transform", std::string("transform: ") + e.what());
  }
}

class ModelReader {
 public:
  ModelReader(std::string_view text, std::string name, LengthUnit unit, const Limits& limits)
      : x_(text, std::move(name)), unit_(unit), limits_(limits) {}

  Mesh Read() {
    if (x_.Next() != Event::kStart || x_.Name() != "model") x_.Fail("the root element is <" + std::string(x_.Name()) + ">, expected <model>");
    const double unit = UnitRatio(FileUnit(x_), unit_);
    CheckRequiredExtensions();
    Mesh out;
    while (NextChild()) {
      if (x_.Name() == "resources") {
        while (NextChild()) x_.Name() == "object" ? ReadObject() : x_.SkipElement();
      } else if (x_.Name() == "build") {
        while (NextChild()) x_.Name() == "item" ? ReadItem(out) : x_.SkipElement();
      } else {
        x_.SkipElement();
      }
    }
    x_.Next();  // only comments and processing instructions may follow the root
    return unit == 1.0 ? out : out.Transformed(Transform::Scale(unit));
  }

 private:
  struct Object {
    Mesh mesh;
    std::vector<std::pair<std::uint32_t, Transform>> components;
    std::string type;
    std::uint64_t vertices = 0;   // with its components', saturating
    std::uint64_t triangles = 0;  // with its components', saturating
    std::uint64_t parts = 1;      // meshes placed when it is added, saturating
    std::uint32_t depth = 1;      // of its component tree
  };

  // The next child of the current element (true), or its end (false).
  bool NextChild() { return x_.Next() == Event::kStart; }

  void CheckRequiredExtensions() {
    const std::optional<std::string> required = x_.AttributeText("requiredextensions");
    if (!required) return;
    std::size_t at = 0;
    while (at < required->size()) {
      const std::size_t end = std::min(required->find(' ', at), required->size());
      const std::string prefix = required->substr(at, end - at);
      at = end + 1;
      if (prefix.empty()) continue;
      const std::string uri = x_.AttributeText("xmlns:" + prefix).value_or("(undeclared prefix " + prefix + ")");
      for (const char* geometric : {"slice", "beamlattice", "volumetric"}) {
        if (uri.find(geometric) != std::string::npos) {
          x_.FailAttribute("requiredextensions", "the model requires the 3MF extension " + uri + ", which gestalt does not read");
        }
      }
    }
  }

  const Object& Lookup(std::uint32_t id, const char* attribute) const {
    const auto it = objects_.find(id);
    if (it == objects_.end()) x_.FailAttribute(attribute, std::string(attribute) + "=\"" + std::to_string(id) + "\" names no object defined before it");
    return it->second;
  }

  void RefuseOtherParts() const {
    if (x_.Attribute("p:path")) x_.FailAttribute("p:path", "objects in other model parts (p:path, production extension) are not read");
  }

  void ReadObject() {
    const std::uint32_t id = x_.Unsigned("id");
    if (objects_.count(id)) x_.FailAttribute("id", "object id " + std::to_string(id) + " is defined twice");
    Object o;
    o.type = x_.AttributeText("type").value_or("model");
    while (NextChild()) {
      if (x_.Name() == "mesh") {
        ReadMesh(o.mesh);
      } else if (x_.Name() == "components") {
        while (NextChild()) {
          if (x_.Name() != "component") {
            x_.SkipElement();
            continue;
          }
          RefuseOtherParts();
          const std::uint32_t ref = x_.Unsigned("objectid");
          const Object& child = Lookup(ref, "objectid");
          o.vertices = std::min<std::uint64_t>(o.vertices + child.vertices, UINT64_MAX / 2);
          o.triangles = std::min<std::uint64_t>(o.triangles + child.triangles, UINT64_MAX / 2);
          o.parts = std::min<std::uint64_t>(o.parts + child.parts, UINT64_MAX / 2);
          o.depth = std::max(o.depth, child.depth + 1);
          if (o.depth > limits_.depth) {
            x_.FailAttribute("objectid", "components nest " + std::to_string(o.depth) + " objects deep" +
                                             LimitHint(limits_.depth, "levels", "--max-depth", "depth"));
          }
          o.components.emplace_back(ref, ReadTransform(x_));
          x_.SkipElement();
        }
      } else {
        x_.SkipElement();
      }
    }
    o.vertices += o.mesh.positions.size();
    o.triangles += o.mesh.triangles.size();
    objects_.emplace(id, std::move(o));
  }

  void ReadMesh(Mesh& m) {
    while (NextChild()) {
      if (x_.Name() == "vertices") {
        while (NextChild()) {
          if (x_.Name() == "vertex") m.positions.emplace_back(x_.Double("x"), x_.Double("y"), x_.Double("z"));
          x_.SkipElement();
        }
      } else if (x_.Name() == "triangles") {
        while (NextChild()) {
          if (x_.Name() == "triangle") {
            Triangle t;
            int k = 0;
            for (const char* v : {"v1", "v2", "v3"}) {
              t[k++] = x_.Unsigned(v);
              if (t[k - 1] >= m.positions.size()) {
                x_.FailAttribute(v, std::string(v) + "=\"" + std::to_string(t[k - 1]) + "\" is out of range (the mesh has " +
                                        std::to_string(m.positions.size()) + " vertices)");
              }
            }
            m.triangles.push_back(t);
          }
          x_.SkipElement();
        }
      } else {
        x_.SkipElement();
      }
    }
  }

  void ReadItem(Mesh& out) {
    RefuseOtherParts();
    const std::uint32_t id = x_.Unsigned("objectid");
    const Object& o = Lookup(id, "objectid");
    if (o.vertices + out.positions.size() > kMaxVertices) {
      x_.Fail("the build expands to more than 2^32-1 vertices, more than a Mesh indexes");
    }
    parts_ = std::min<std::uint64_t>(parts_ + o.parts, UINT64_MAX / 2);
    triangles_ = std::min<std::uint64_t>(triangles_ + o.triangles, UINT64_MAX / 2);
    if (parts_ > limits_.placements) {
      x_.Fail("the build places " + Grouped(parts_) + " objects and components so far" +
              LimitHint(limits_.placements, "placements", "--max-placements", "placements"));
    }
    if (triangles_ > limits_.triangles) {
      x_.Fail("the build expands to " + Grouped(triangles_) + " triangles so far" +
              LimitHint(limits_.triangles, "triangles", "--max-triangles", "triangles"));
    }
    const Transform t = ReadTransform(x_);
    if (o.type != "support" && o.type != "other") Add(o, t, out);
    x_.SkipElement();
  }

  // The object's mesh and its components' (depth first, in document order), placed by `t`;
  // iterative, so a long chain of components cannot overflow the stack.
  void Add(const Object& root, const Transform& t, Mesh& out) const {
    std::vector<std::pair<const Object*, Transform>> stack = {{&root, t}};
    while (!stack.empty()) {
      const auto [o, placed] = stack.back();
      stack.pop_back();
      if (!o->mesh.triangles.empty() || !o->mesh.positions.empty()) {
        out.Append(placed.IsIdentity() ? o->mesh : o->mesh.Transformed(placed));
      }
      for (auto c = o->components.rbegin(); c != o->components.rend(); ++c) stack.emplace_back(&objects_.at(c->first), placed * c->second);
    }
  }

  XmlScanner x_;
  LengthUnit unit_;
  const Limits& limits_;
  std::map<std::uint32_t, Object> objects_;
  std::uint64_t parts_ = 0;
  std::uint64_t triangles_ = 0;
};

}  // namespace

Mesh Read3mf(ByteStream& in, LengthUnit unit, const Limits& limits) {
  const std::string_view bytes = in.ReadRest();
  const ZipReader zip(bytes, in);
  const std::string part = ModelPart(zip, in, limits);
  const int entry = zip.Find(part);
  if (entry < 0) in.FailAt(0, "the 3MF archive has no model part '" + part + "'");
  const std::string text = zip.Extract(entry, limits.bytes);
  Mesh m = ModelReader(text, in.Name() + "/" + part, unit, limits).Read();
  CheckPlacedPositions(m, in.Name());
  return m;
}

}  // namespace gestalt::internal
