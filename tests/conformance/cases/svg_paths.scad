// Our own case: SVG path data (M L H V C S Q T A Z, relative forms, implicit line-to, numbers
// without separators and with exponents), an open path stroked, holes by even-odd fill.
linear_extrude(height = 1) import("svg_paths.svg");
