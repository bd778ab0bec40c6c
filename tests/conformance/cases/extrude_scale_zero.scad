// linear_extrude with a zero scale: a point top, and a segment top (symmetric shapes), twisted.
linear_extrude(height = 5, scale = 0) square(4, center = true);
translate([6, 0, 0]) linear_extrude(height = 10, scale = [1, 0], slices = 2) polygon([[20, 0], [0, 10], [0, -10]]);
translate([30, 0, 0]) linear_extrude(height = 3, scale = [0, 1], twist = 90, slices = 3) square(2, center = true);
translate([36, 0, 0]) linear_extrude(height = 3, scale = [0, 1], slices = 3) circle(2, $fn = 12);
