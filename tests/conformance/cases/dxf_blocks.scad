// import() of INSERTs of a block (scaled, rotated), moved by origin, and of a missing file.
linear_extrude(1) import("shapes.dxf", layer = "blocks");
translate([30, 0, 0]) linear_extrude(2) import("shapes.dxf", layer = "blocks", origin = [1, 1], scale = 2);
translate([0, 30, 0]) linear_extrude(1) import("gestalt_no_such_file.dxf");
