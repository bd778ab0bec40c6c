// import() of DXF arcs, lines and a circle (one layer), with OpenSCAD's fragments, and moved by origin.
linear_extrude(2) import("shapes.dxf", layer = "plate");
translate([0, 20, 0]) linear_extrude(1) import("shapes.dxf", layer = "plate", origin = [5, 3], $fn = 24);
