// The subcommands of the `gestalt` command. Each takes its arguments (after the subcommand
// name) and returns the exit code: 0 success, 1 a negative answer (check found problems),
// 2 an error. Errors are thrown (gestalt::Error or UsageError) and reported by main.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "io/read_input.h"

namespace gestalt::tools {

// A wrong command line: main prints it with the usage hint and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Args = std::vector<std::string>;

// Splits arguments into positional ones and flags; refuses flags not in `switches` (no value)
// or `valued` (one value).
struct Parsed {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> flags;  // name, value ("" for a switch)
  bool Has(const std::string& name) const;
  std::string Value(const std::string& name) const;
  // The flag's value as a number, `fallback` when absent; UsageError when it is not a number.
  double Number(const std::string& name, double fallback) const;
};
Parsed Parse(const Args& args, const std::vector<std::string>& switches, const std::vector<std::string>& valued);
// Prints `text` and returns true when args ask for --help.
bool WantsHelp(const Args& args, const char* text);
// The reading options of an input file: -D name=value (for .scad models), repeatable, and
// the limits (--max-triangles N, --max-primitive-triangles N, --max-placements N, --max-bytes N,
// --max-depth N: kernel/core/limits.h), which every command accepts.
InputOptions InputFrom(const Parsed& p);
Limits LimitsFrom(const Parsed& p);

int Info(const Args& args);
int Convert(const Args& args);
int Check(const Args& args);
int Compare(const Args& args);
int Render(const Args& args);
int Terrain(const Args& args);         // tools/procedural_command.cpp
int LSystemCommand(const Args& args);  // tools/procedural_command.cpp
int Particles(const Args& args);      // tools/particles_command.cpp
int SimplifyCommand(const Args& args);  // tools/simplify_command.cpp
int Offset(const Args& args);          // tools/volume_command.cpp
int Voxelize(const Args& args);        // tools/volume_command.cpp

}  // namespace gestalt::tools
