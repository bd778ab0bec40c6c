// 3MF writer: the three parts a 3MF consumer needs ([Content_Types].xml, _rels/.rels and
// 3D/3dmodel.model), deflated into a ZIP archive. One object of type "model" in the mesh's unit,
// one build item; coordinates as the shortest decimals that read back to the same doubles, so
// the round trip is exact. A mesh without triangles is written as a model without objects (a
// 3MF mesh object needs triangles). Normals and faceIds are not stored.
#include <string>

#include "io/internal/mesh_formats.h"
#include "io/internal/number_text.h"
#include "io/internal/zip.h"

namespace gestalt::internal {
namespace {

constexpr std::string_view kContentTypes =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">"
    "<Default Extension=\"rels\" ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>"
    "<Default Extension=\"model\" ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/></Types>\n";

constexpr std::string_view kRelationships =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
    "<Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
    "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/></Relationships>\n";

std::string ModelXml(const Mesh& mesh, LengthUnit unit) {
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<model unit=\"" + std::string(ThreeMfUnitName(unit)) + "\" xml:lang=\"en-US\" xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
      " <resources>\n";
  if (!mesh.triangles.empty()) {
    xml.reserve(xml.size() + mesh.positions.size() * (3 * kMaxDoubleChars + 32) + mesh.triangles.size() * (3 * 10 + 32));
    xml += "  <object id=\"1\" type=\"model\">\n   <mesh>\n    <vertices>\n";
    char line[3 * kMaxDoubleChars + 64];
    for (const Vec3& p : mesh.positions) {
      char* at = line;
      auto put = [&at](std::string_view s) { at = std::copy(s.begin(), s.end(), at); };
      put("     <vertex x=\"");
      at = WriteDouble(at, p.x());
      put("\" y=\"");
      at = WriteDouble(at, p.y());
      put("\" z=\"");
      at = WriteDouble(at, p.z());
      put("\"/>\n");
      xml.append(line, at);
    }
    xml += "    </vertices>\n    <triangles>\n";
    for (const Triangle& t : mesh.triangles) {
      char* at = line;
      auto put = [&at](std::string_view s) { at = std::copy(s.begin(), s.end(), at); };
      put("     <triangle v1=\"");
      at = WriteInteger(at, t[0]);
      put("\" v2=\"");
      at = WriteInteger(at, t[1]);
      put("\" v3=\"");
      at = WriteInteger(at, t[2]);
      put("\"/>\n");
      xml.append(line, at);
    }
    xml += "    </triangles>\n   </mesh>\n  </object>\n";
  }
  xml += " </resources>\n <build>\n";
  if (!mesh.triangles.empty()) xml += "  <item objectid=\"1\"/>\n";
  xml += " </build>\n</model>\n";
  return xml;
}

}  // namespace

void Write3mf(const Mesh& mesh, LengthUnit unit, ByteSink& out) {
  ZipWriter zip;
  zip.Add("[Content_Types].xml", kContentTypes);
  zip.Add("_rels/.rels", kRelationships);
  zip.Add("3D/3dmodel.model", ModelXml(mesh, unit));
  zip.Finish(out);
}

}  // namespace gestalt::internal
