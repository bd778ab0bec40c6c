// resize() of a boolean, inside a difference (OpenSCAD's resize-convexity test, our numbers).
$fn = 20;
difference() {
  resize([40, 40, 12], convexity = 2) difference() { cube([10, 10, 5], center = true); cylinder(8, center = true); }
  translate([12, 12, 0]) cube([10, 10, 20], center = true);
}
