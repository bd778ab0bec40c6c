// Computed infinities and NaN: the .csg writes inf and nan, which OpenSCAD reads as undef.
cube(1);
translate([2, 0, 0]) cube([1/0, 1, 1]);
translate([4, 0, 0]) sphere(0/0, $fn = 8);
translate([6, 0, 0]) scale([1, 1/0, 1]) cube(1);
translate([8, 0, 0]) cylinder(h = 1/0, r = 1, $fn = 6);
