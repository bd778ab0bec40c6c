// Our own case: import() of SVG basic shapes, strokes of lines and polylines (caps, widths
// from attributes and style), nested group transforms, defs and use (skipped as OpenSCAD).
linear_extrude(height = 2) import("svg_shapes.svg");
