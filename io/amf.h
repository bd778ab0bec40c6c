// AMF files as OpenSCAD 2021.01's import() reads them: every <object>'s mesh (its <vertices>
// and the triangles of all its <volume>s), plain XML or a ZIP archive holding it (its first
// entry). Units, materials, colours, metadata and constellations are ignored, as 2021.01
// ignores them (a unit other than millimetre gets a warning).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt {

// One mesh per object, in file order. Throws Error when the file cannot be read, ParseError
// (file:line:column, or the byte for a bad archive) for malformed XML, a coordinate or index
// that is not a number, or a triangle corner beyond its object's vertices.
std::vector<Mesh> ReadAmf(const std::string& path, const std::function<void(const std::string&)>& warn);

}  // namespace gestalt
