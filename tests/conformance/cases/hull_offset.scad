// Our own case: 3D and 2D hull, offset r / delta / chamfer, 2D booleans, minkowski of convex parts.
hull() { cube(3); translate([8, 2, 1]) sphere(r = 2, $fn = 16); }
translate([20, 0, 0]) linear_extrude(height = 2) offset(r = 1.5, $fn = 24) difference() { square(8, center = true); square(3, center = true); }
translate([0, 20, 0]) linear_extrude(height = 2) offset(delta = 1) polygon([[0, 0], [6, 0], [3, 5]]);
translate([20, 20, 0]) linear_extrude(height = 2) offset(delta = 1, chamfer = true) union() { square(5); translate([3, 3]) square(5); }
translate([40, 0, 0]) linear_extrude(height = 3) hull() { circle(r = 2, $fn = 12); translate([6, 0]) circle(r = 1, $fn = 12); }
translate([40, 20, 0]) minkowski() { cube([4, 3, 2]); sphere(r = 1, $fn = 12); }
translate([0, 40, 0]) linear_extrude(height = 2) offset(r = -0.5, $fn = 16) intersection() { circle(r = 5, $fn = 30); square(7, center = true); }
