// minkowski() of two non-convex operands: a frame and a small L.
minkowski() {
  difference() { cube(6, center = true); cube([2, 2, 8], center = true); }
  difference() { cube(1); translate([0.4, 0.4, -1]) cube(2); }
}
