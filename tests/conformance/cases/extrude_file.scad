// Our own case: linear_extrude and rotate_extrude of a DXF file (file, layer, origin; the DXF
// read at linear_extrude's top x scale, at rotate_extrude's scale), as OpenSCAD 2021.01.
linear_extrude(file = "shapes.dxf", layer = "frame", height = 3, origin = [1, 2]);
translate([0, 30, 0]) linear_extrude(file = "shapes.dxf", layer = "plate", height = 4, scale = 0.5, twist = 20, slices = 4);
translate([0, 60, 0]) linear_extrude(file = "shapes.dxf", layer = "blocks", height = 2, center = true);
translate([80, 0, 0]) rotate_extrude(file = "shapes.dxf", layer = "frame", origin = [-20, 0], $fn = 16);
translate([80, 80, 0]) rotate_extrude(file = "shapes.dxf", layer = "plate", origin = [-10, 0], scale = 0.5, angle = 270, $fn = 24);
translate([0, 100, 0]) linear_extrude(file = "gestalt_no_such_file.dxf", height = 1);
