// resize() with auto on every axis, on one axis, and in 2D.
resize([20, 0, 0], auto = true) sphere(3, $fn = 16);
translate([0, 30, 0]) resize([0, 0, 8], auto = [true, false, false]) cylinder(r = 2, h = 4, $fn = 12);
translate([30, 30, 0]) linear_extrude(2) resize([6, 0], auto = true) square([2, 1]);
