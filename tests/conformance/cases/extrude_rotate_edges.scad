// rotate_extrude: a profile touching the axis, angles below and beyond a half turn, negative.
rotate_extrude($fn = 16) polygon([[0, 0], [3, 0], [0, 4]]);
translate([10, 0, 0]) rotate_extrude(angle = 90, $fn = 16) translate([2, 0]) square(1);
translate([20, 0, 0]) rotate_extrude(angle = -200, $fn = 20) polygon([[0, 0], [2, 1], [0, 2]]);
translate([30, 0, 0]) rotate_extrude(angle = 270, $fn = 12) difference() { translate([1, 0]) square([3, 3]); translate([2, 1]) square(1); }
