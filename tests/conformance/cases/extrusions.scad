// Our own case: linear_extrude with twist, scale and centre; rotate_extrude full and partial.
linear_extrude(height = 10, twist = 90, slices = 8) square(4, center = true);
translate([10, 0, 0]) linear_extrude(height = 8, scale = [0.5, 1.5], center = true) circle(r = 3, $fn = 10);
translate([20, 0, 0]) linear_extrude(height = 6, twist = -120, scale = 0.3) polygon([[0, 0], [4, 0], [4, 4], [2, 2], [0, 4]]);
translate([0, 20, 0]) rotate_extrude($fn = 24) translate([4, 0]) circle(r = 1.5, $fn = 12);
translate([15, 20, 0]) rotate_extrude(angle = 135, $fa = 10) polygon([[2, 0], [5, 0], [5, 3], [2, 1]]);
translate([30, 20, 0]) rotate_extrude() square([3, 5]);
