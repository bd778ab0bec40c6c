// projection() shadows: a part with a hole, and the same part tilted.
module part() difference() { cube([10, 10, 4]); translate([5, 5, -1]) cylinder(r = 2, h = 6, $fn = 16); translate([1, 1, 2]) cube([3, 3, 3]); }
linear_extrude(1) projection() part();
translate([14, 0, 0]) linear_extrude(1) projection(cut = false) rotate([30, 20, 0]) part();
