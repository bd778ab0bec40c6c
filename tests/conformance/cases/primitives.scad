// Our own case: every 3D primitive, with $fn and with $fa/$fs.
cube([3, 4, 5]);
translate([10, 0, 0]) cube(4, center = true);
translate([0, 10, 0]) sphere(r = 3, $fn = 20);
translate([10, 10, 0]) sphere(d = 5);
translate([20, 0, 0]) cylinder(h = 5, r = 2, $fn = 17);
translate([20, 10, 0]) cylinder(h = 6, r1 = 3, r2 = 1, center = true);
translate([30, 0, 0]) cylinder(h = 4, r1 = 0, r2 = 2, $fa = 5, $fs = 0.5);
translate([30, 10, 0]) polyhedron(points = [[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 0, 4]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);
