// User-defined interpretation of L-system words (lecture 8.3.2, remarks 8.7.3-8.7.4): a table
// from symbols to turtle actions, so that any grammar, e.g. the lecture's zK grammar with its
// "(...) = a branch to the left", draws, and a symbol can place instanced geometry (a leaf, a
// blossom). An action gets the Turtle and the module's parameters (kernel/procedural/
// parametric_lsystem.h); Python binds a callable per symbol the same way.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "kernel/procedural/parametric_lsystem.h"
#include "kernel/procedural/turtle.h"

namespace gestalt {

using SymbolAction = std::function<void(Turtle&, const std::vector<double>& params)>;

class Interpretation {
 public:
  // Nothing drawn: every symbol ignored.
  Interpretation() = default;
  // The turtle commands of turtle.h: F G forward, f move, + - turn, & ^ pitch, \ / roll, |, [ ];
  // a module's first parameter replaces the step or the angle (F(2.5), +(30)).
  static Interpretation Standard();
  // The lecture's zK grammar (8.3.2): z a branch segment (forward), ( a branch to the left
  // (push, turn by +angle), [ a branch to the right (push, turn by -angle), ) and ] end it (pop),
  // I a leaf (instance 0), B a blossom (instance 1); the bud K draws nothing.
  static Interpretation ZK();

  void Set(char symbol, SymbolAction action);
  // Commands, comma separated, each optionally with arguments: forward(len), move(len),
  // turn(deg), pitch(deg), roll(deg), turnaround, push, pop, width(w), instance(geometry[, scale]).
  // Arguments are expressions (internal/lsystem_expr.h) of p0 ... p9 (the module's parameters),
  // step, angle, width and depth (the turtle's); a command without one takes p0 when the module
  // has a parameter, else the turtle's step or angle. Throws InvalidInput naming the symbol and
  // the command for a syntax error or an unknown command.
  void Set(char symbol, const std::string& commands);
  void Clear(char symbol) { actions_[static_cast<unsigned char>(symbol)] = nullptr; }
  const SymbolAction& Find(char symbol) const { return actions_[static_cast<unsigned char>(symbol)]; }

 private:
  std::array<SymbolAction, 256> actions_{};
};

struct TurtleDrawing {
  TurtlePath path;
  std::vector<TurtleInstance> instances;
};

// Runs each module's action in order. The word's brackets are the actions' business (a pop
// without a push throws InvalidInput from the turtle).
TurtleDrawing Interpret(const ModuleWord& word, const Interpretation& interpretation, const TurtleOptions& options = {});

// Every instance's geometry placed in its frame (x = heading, y = left, z = up, scaled), in one
// mesh; faceIds are the geometry indices. Throws InvalidInput for an instance of a geometry that
// is not given.
Mesh InstanceMesh(const std::vector<TurtleInstance>& instances, const std::vector<Mesh>& geometries);

}  // namespace gestalt
