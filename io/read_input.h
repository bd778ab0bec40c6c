// Reading any supported input into a Mesh: mesh files (mesh_io.h) and OpenSCAD .csg designs
// (csg_reader.h, evaluated) and .scad models (scad_input.h, through openscad). What the `gestalt` commands read.
#pragma once

#include <map>
#include <string>

#include "io/unit.h"
#include "kernel/core/limits.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

struct InputOptions {
  double tolerance = 0.0;  // .csg: > 0 uses gestalt's tessellation (CsgReadOptions); .bpt: chordal (default 1e-3)
  std::map<std::string, std::string> defines;  // .scad: OpenSCAD's -D name=value
  bool fast = false;       // .csg: booleans on the fast engine (CsgReadOptions::engine)
  LengthUnit unit = LengthUnit::kMillimetre;  // 3MF, glTF: the unit their lengths convert to (mesh_io.h)
  Limits limits = {};      // what any input may expand to (kernel/core/limits.h)
};

// True when the path names a .csg file (case-insensitive extension).
bool IsCsgPath(const std::string& path);
// ReadCsgMesh for .csg, ReadScadSolid for .scad (scad_input.h), ReadBptAsMesh for .bpt,
// ReadMesh for the mesh formats. Throws FileError for a folder or a file that cannot be
// opened, InvalidInput naming every accepted extension for another.
Mesh ReadAnyMesh(const std::string& path, const InputOptions& options = {});

}  // namespace gestalt
