// AMF objects (amf.h), on our XML scanner and ZIP reader.
#include "io/amf.h"

#include <cerrno>
#include <cmath>
#include <array>
#include <cctype>
#include <cstdlib>

#include "io/internal/byte_stream.h"
#include "io/internal/whole_file.h"
#include "io/internal/xml_scanner.h"
#include "io/internal/zip.h"
#include "kernel/core/limits.h"

namespace gestalt {
namespace {

std::string Trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

double NumberOf(const internal::XmlScanner& x) {
  const std::string t = Trimmed(x.Text());
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    x.Fail("<" + std::string(x.Name()) + "> holds '" + t + "', expected a finite number");
  }
  return v;
}

std::vector<Mesh> ReadXml(std::string_view text, const std::string& name, const std::function<void(const std::string&)>& warn) {
  internal::XmlScanner x(text, name);
  using Event = internal::XmlScanner::Event;
  std::vector<Mesh> meshes;
  bool inObject = false, inVertex = false, inTriangle = false;
  Vec3 vertex = Vec3::Zero();
  std::array<double, 3> corners{0, 0, 0};
  bool constellationNoted = false;
  for (Event e = x.Next(); e != Event::kDone; e = x.Next()) {
    const std::string_view n = x.LocalName();
    if (e == Event::kStart) {
      if (n == "amf") {
        const std::string unit = x.AttributeText("unit").value_or("millimeter");
        if (unit != "millimeter") warn("import(): AMF unit '" + unit + "' ignored, read as millimetres (as OpenSCAD 2021.01)");
      } else if (n == "object") {
        meshes.emplace_back();
        inObject = true;
      } else if (n == "constellation" && !constellationNoted) {
        warn("import(): AMF constellations are not read (as OpenSCAD 2021.01): skipped");
        constellationNoted = true;
      } else if (inObject && n == "vertex") {
        inVertex = true;
        vertex = Vec3::Zero();
      } else if (inVertex && (n == "x" || n == "y" || n == "z")) {
        vertex[n == "x" ? 0 : n == "y" ? 1 : 2] = NumberOf(x);
      } else if (inObject && n == "triangle") {
        inTriangle = true;
        corners = {0, 0, 0};
      } else if (inTriangle && (n == "v1" || n == "v2" || n == "v3")) {
        const double v = NumberOf(x);
        const std::size_t count = meshes.back().positions.size();
        if (v < 0 || v != std::floor(v) || v >= double(count)) {
          x.Fail("triangle corner " + Trimmed(x.Text()) + " is not one of the object's " + std::to_string(count) + " vertices");
        }
        corners[std::size_t(n[1] - '1')] = v;
      }
    } else {
      if (n == "object") inObject = false;
      if (n == "vertex" && inVertex) {
        meshes.back().positions.push_back(vertex);
        inVertex = false;
      }
      if (n == "triangle" && inTriangle) {
        meshes.back().triangles.push_back({std::uint32_t(corners[0]), std::uint32_t(corners[1]), std::uint32_t(corners[2])});
        inTriangle = false;
      }
    }
  }
  return meshes;
}

}  // namespace

std::vector<Mesh> ReadAmf(const std::string& path, const std::function<void(const std::string&)>& warn) {
  const std::string bytes = internal::ReadWholeFile(path);
  if (bytes.starts_with("PK\x03\x04")) {
    const internal::ByteStream in(std::string_view(bytes), path);
    const internal::ZipReader zip(bytes, in);
    if (zip.Count() == 0) in.FailAt(0, "the ZIP archive holds no AMF file");
    return ReadXml(zip.Extract(0, Limits{}.bytes), path + "/(first entry)", warn);  // the default inflation limit (docs/LIMITS.md)
  }
  return ReadXml(bytes, path, warn);
}

}  // namespace gestalt
