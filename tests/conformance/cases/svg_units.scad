// Our own case: SVG units (in, cm, unitless at dpi), viewBox with preserveAspectRatio slice
// and its alignment, import(dpi, center).
linear_extrude(height = 1) import("svg_units.svg");
translate([0, 40, 0]) linear_extrude(height = 1) import("svg_units_px.svg");
translate([0, 120, 0]) linear_extrude(height = 1) import("svg_units_px.svg", dpi = 96, center = true);
translate([120, 0, 0]) linear_extrude(height = 1) import("svg_units_px.svg", dpi = 300);
