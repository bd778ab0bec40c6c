// import() of closed LWPOLYLINEs (the inner one a hole, even-odd), scaled, rotated about x.
linear_extrude(3) import("shapes.dxf", layer = "frame");
translate([20, 0, 0]) rotate([90, 0, 0]) linear_extrude(1) import("shapes.dxf", layer = "frame", scale = 0.5);
