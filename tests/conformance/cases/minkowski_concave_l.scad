// minkowski() of a concave L (one difference, so it is decomposed by its boundary) with a sphere.
minkowski() {
  difference() { cube([10, 8, 3]); translate([2, 2, -1]) cube([10, 10, 5]); }
  sphere(1, $fn = 10);
}
