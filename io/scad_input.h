// OpenSCAD .scad models as input: the installed `openscad` exports the .csg, which gestalt's
// reader evaluates (csg_reader.h).
//
// `openscad -o x.csg [-D name=value ...] part.scad` runs once per (file content, defines,
// openscad program); its .csg is cached in `cacheDirectory` (default
// $XDG_CACHE_HOME/gestalt/scad, else ~/.cache/gestalt/scad) under a hash of those, so a second
// read costs no openscad run. Beside each .csg a .deps record lists the files the run read
// (OpenSCAD's -d make rule: the model, its include / use libraries, imported files) with a
// hash of their contents; when any of them has changed (or vanished, or appeared) the model
// is exported again. OpenSCAD's warnings go to the warning sink; its
// errors make an Error carrying OpenSCAD's own message (file and line in the .scad). Without
// openscad on PATH the Error names the Debian package.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "io/csg_reader.h"

namespace gestalt {

struct ScadOptions {
  std::map<std::string, std::string> defines;  // -D name=value (value in OpenSCAD syntax)
  std::string openscad = "openscad";           // the program (looked up on PATH)
  std::string cacheDirectory;                  // empty: the default above
  std::function<void(const std::string&)> warn = {};  // OpenSCAD's warnings; null: stderr
};

// True when the path ends in .scad (case-insensitive).
bool IsScadPath(const std::string& path);

// The path of the .csg OpenSCAD exports for `scadPath` (from the cache when present).
std::string ExportScadCsg(const std::string& scadPath, const ScadOptions& options = {});

// The .scad's design: its .csg read with `csg` (errors and warnings name the cached .csg's
// lines; imports resolve against the .scad's folder, as OpenSCAD resolves them).
CsgDesign ReadScadDesign(const std::string& scadPath, const ScadOptions& scad = {}, const CsgReadOptions& csg = {});
// The evaluated 3D result (EvaluateCsgDesign).
Solid ReadScadSolid(const std::string& scadPath, const ScadOptions& scad = {}, const CsgReadOptions& csg = {});

}  // namespace gestalt
