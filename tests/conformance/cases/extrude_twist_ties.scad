// Twisted extrusions whose side quads have equal diagonals: a corner on the axis, both twists.
linear_extrude(height = 20, twist = 45, slices = 10) square([10, 10]);
translate([20, 0, 0]) linear_extrude(height = 20, twist = -45, slices = 10) square([10, 10]);
translate([40, 0, 0]) linear_extrude(height = 6, scale = [1, 0.4]) square([4, 2], center = true);
