// resize() to a fixed size, of a part not at the origin (scaled about the origin).
translate([30, 0, 0]) resize([10, 5, 3]) cube([2, 3, 4]);
resize([12, 12, 4]) translate([1, 1, 0]) difference() { cylinder(r = 3, h = 2, $fn = 20); cylinder(r = 1, h = 5, center = true, $fn = 20); }
