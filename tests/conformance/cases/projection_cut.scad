// projection(cut = true) of a part with a hole and a pocket, and of a sphere off centre.
module part() difference() { cube([10, 10, 4]); translate([5, 5, -1]) cylinder(r = 2, h = 6, $fn = 16); translate([1, 1, 2]) cube([3, 3, 3]); }
linear_extrude(1) projection(cut = true) translate([0, 0, -3]) part();
translate([12, 0, 0]) linear_extrude(1) projection(cut = true) translate([0, 0, 7]) sphere(r = 10, $fn = 24);
